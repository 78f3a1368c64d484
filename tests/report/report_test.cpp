// The report rendered in a real browser (headless Chromium): every case and every figure is
// there and drawn. The screenshot is kept at <build>/report/report.png to be looked at.
#include "footing/report.hpp"

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <string>

#include "support/process.hpp"

namespace {

namespace fs = std::filesystem;

using footing::test::capture;

std::string chromium(const std::string& args) {
  const fs::path profile =
      fs::temp_directory_path() / ("footing-chromium-" + std::to_string(::getpid()));
  int code = 0;
  const std::string out = capture(
      "chromium --headless --no-sandbox --disable-gpu --disable-quic --no-first-run "
      "--disable-background-networking "
      "--disable-component-update --disable-sync --hide-scrollbars --user-data-dir=" +
          profile.string() + " " + args + " 2>/dev/null",
      &code);
  fs::remove_all(profile);
  EXPECT_EQ(code, 0)
      << "chromium failed: is Debian's chromium installed (scripts/install-deps.sh)?";
  return out;
}

TEST(Report, EveryFigureOfEveryBuiltinCaseIsDrawnInABrowser) {
  const fs::path dir = fs::path(FOOTING_BINARY_DIR) / "report";
  fs::create_directories(dir);
  int code = 0;
  const std::string said =
      capture(std::string(FOOTING_BINARY_DIR) + "/footing report --out " + dir.string(), &code);
  ASSERT_EQ(code, 0);
  EXPECT_NE(said.find("index.html"), std::string::npos);
  std::ifstream in(dir / "index.html");
  std::string html((std::istreambuf_iterator<char>(in)), {});
  // The page loads nothing from outside.
  EXPECT_EQ(html.find("http://"), html.find("http://www.w3.org/2000/svg"));
  EXPECT_EQ(html.find("https://"), std::string::npos);
  EXPECT_EQ(html.find("<script"), std::string::npos);
  EXPECT_NE(html.find("<animate "), std::string::npos);  // the motion plays offline (SMIL)

  // A copy with a check that measures every figure once the page has laid out.
  const std::string check = R"(<script>
window.addEventListener('load', () => {
  const figs = [...document.querySelectorAll('div.figure > svg')];
  const drawn = s => { const r = s.getBoundingClientRect();
    return r.width > 100 && r.height > 100 && s.querySelectorAll('line,polyline,polygon,path,rect,circle').length > 5; };
  document.body.setAttribute('data-check', JSON.stringify({
    cases: document.querySelectorAll('section.case').length,
    summary_rows: document.querySelectorAll('main > table tr').length - 1,
    figures: figs.length, undrawn: figs.filter(s => !drawn(s)).length }));
});
</script>)";
  const fs::path probe = dir / "check.html";
  std::ofstream(probe) << std::regex_replace(html, std::regex("</body>"), check + "</body>");
  const std::string dom =
      chromium("--virtual-time-budget=10000 --dump-dom file://" + probe.string());
  std::smatch m;
  ASSERT_TRUE(std::regex_search(dom, m, std::regex("data-check=\"([^\"]*)\"")))
      << dom.substr(0, 400);
  const auto j = nlohmann::json::parse(std::regex_replace(m[1].str(), std::regex("&quot;"), "\""));
  const auto builtin = footing::builtin_report_cases();
  const long cases = static_cast<long>(builtin.size());
  const long moving = std::count_if(builtin.begin(), builtin.end(),
                                    [](const auto& c) { return c.scenario.t_end > 0; });
  EXPECT_GE(moving, 3);  // the sinusoid, the Fourier zig-zag and a slope
  EXPECT_EQ(j["cases"].get<long>(), cases);
  EXPECT_EQ(j["summary_rows"].get<long>(), cases);
  // Per case the diagram and five sweep plots; per moving case the animation and four time plots.
  EXPECT_EQ(j["figures"].get<long>(), 6 * cases + 5 * moving);
  EXPECT_EQ(j["undrawn"].get<long>(), 0);
  fs::remove(probe);

  const fs::path shot = dir / "report.png";
  fs::remove(shot);
  chromium("--window-size=1400,3200 --screenshot=" + shot.string() + " file://" +
           (dir / "index.html").string());
  ASSERT_TRUE(fs::exists(shot));
  EXPECT_GT(fs::file_size(shot), 50'000u);
}

}  // namespace
