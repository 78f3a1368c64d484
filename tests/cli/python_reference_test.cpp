// footing sweep against the Python references of bench/reference/ (SciPy per pose, vectorised
// NumPy), a few hundred poses on each default case: agreement only, no timing.
#include <gtest/gtest.h>

#include <string>

#include "support/process.hpp"

namespace {

// Debian's interpreter, where python3-numpy, python3-scipy and python3-yaml install.
const std::string kPython = "/usr/bin/python3";

std::string compare(const std::string& args, int* code) {
  return footing::test::capture(kPython + " " + FOOTING_SOURCE_DIR +
                                    "/bench/reference/compare.py --footing " + FOOTING_BINARY_DIR +
                                    "/footing --check-only " + args + " 2>&1",
                                code);
}

int count(const std::string& text, const std::string& what) {
  int n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(PythonReference, AgreesWithFootingSweep) {
  int code = -1;
  const std::string out = compare("", &code);
  EXPECT_EQ(code, 0) << out;
  EXPECT_NE(out.find("agreement: all fields within tolerance"), std::string::npos) << out;
  // Both default cases, every pose valid for the hand model, and every planted error caught.
  EXPECT_EQ(count(out, "301 of 301 poses with tip B on the terrain and no body contact"), 2) << out;
  EXPECT_EQ(count(out, "wrong footing values caught against"), 4) << out;
  EXPECT_EQ(count(out, ": 57 of 57"), 4) << out;
  EXPECT_EQ(count(out, "FAIL"), 0) << out;
}

TEST(PythonReference, AWrongFootingValueFails) {
  // Each just above its tolerance: 1e-10 m or rad, 1e-9 for friction, 1e-9 m·g for forces.
  for (const std::string perturb :
       {"pitch=2e-10", "contact_B_x=2e-10", "contact_B_y=-2e-10", "vertical_mu_required=2e-9",
        "mu_star_A=2e-9", "lambda_at_mu_star=2e-8", "lambda_hi=-2e-8"}) {
    int code = -1;
    const std::string out = compare("--poses 21 --case " + std::string(FOOTING_SOURCE_DIR) +
                                        "/examples/sinusoid.yaml=0:0.4 --perturb " + perturb,
                                    &code);
    SCOPED_TRACE(perturb);
    EXPECT_EQ(code, 3) << out;
    const std::string column = perturb.substr(0, perturb.find('='));
    EXPECT_EQ(count(out, "FAIL(21)"), 2) << out;  // that column, all 21 rows, against both
    EXPECT_NE(out.find("   " + column + " "), std::string::npos) << out;
    EXPECT_NE(out.find("agreement: FAILED"), std::string::npos) << out;
  }
}

}  // namespace
