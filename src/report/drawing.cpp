// The drawing's two back ends: SVG through svg::Canvas, PDF through cairo's PDF surface.
#include "report/drawing.hpp"

#include <cairo-pdf.h>
#include <cairo.h>
#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

#include "report/svg.hpp"

namespace footing::drawing {
namespace {

constexpr double kMmPerPt = 25.4 / 72;

std::string points_text(const std::vector<Point>& pts) {
  std::string s;
  for (const Point& p : pts) s += fmt::format("{}{:.2f},{:.2f}", s.empty() ? "" : " ", p.x, p.y);
  return s;
}

std::string pen_extra(const Pen& pen) {
  std::string s = pen.round ? R"( stroke-linecap="round")" : "";
  if (!pen.dash.empty()) {
    s += R"( stroke-dasharray=")";
    for (std::size_t i = 0; i < pen.dash.size(); ++i)
      s += fmt::format("{}{:.2f}", i ? " " : "", pen.dash[i]);
    s += '"';
  }
  return s;
}

std::string common_extra(const std::string& role, int clip) {
  std::string s;
  if (!role.empty()) s += fmt::format(R"( class="{}")", svg::escape(role));
  if (clip >= 0) s += fmt::format(R"x( clip-path="url(#clip{})")x", clip);
  return s;
}

const char* anchor_name(Anchor a) {
  return a == Anchor::start ? "start" : a == Anchor::middle ? "middle" : "end";
}

// #rrggbb as cairo's components in [0, 1].
void set_colour(cairo_t* cr, const std::string& hex, double alpha = 1) {
  unsigned v = 0;
  if (hex.size() != 7 || hex[0] != '#' || std::sscanf(hex.c_str() + 1, "%6x", &v) != 1)
    throw std::logic_error("drawing: colour " + hex + " is not #rrggbb");
  cairo_set_source_rgba(cr, ((v >> 16) & 0xff) / 255.0, ((v >> 8) & 0xff) / 255.0,
                        (v & 0xff) / 255.0, alpha);
}

void draw_pdf(cairo_t* cr, const Drawing& d, const Shape& s) {
  if (s.points.empty()) return;
  cairo_save(cr);
  if (s.clip >= 0) {
    const Box& b = d.clips[static_cast<std::size_t>(s.clip)];
    cairo_rectangle(cr, b.x0, b.y0, b.x1 - b.x0, b.y1 - b.y0);
    cairo_clip(cr);
  }
  cairo_move_to(cr, s.points[0].x, s.points[0].y);
  for (std::size_t i = 1; i < s.points.size(); ++i) cairo_line_to(cr, s.points[i].x, s.points[i].y);
  if (s.closed) cairo_close_path(cr);
  if (s.closed && !s.fill.empty()) {
    set_colour(cr, s.fill, s.fill_opacity);
    s.pen ? cairo_fill_preserve(cr) : cairo_fill(cr);
  }
  if (s.pen) {
    set_colour(cr, s.pen->colour);
    cairo_set_line_width(cr, s.pen->width);
    cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
    cairo_set_line_cap(cr, s.pen->round ? CAIRO_LINE_CAP_ROUND : CAIRO_LINE_CAP_BUTT);
    cairo_set_dash(cr, s.pen->dash.data(), static_cast<int>(s.pen->dash.size()), 0);
    cairo_stroke(cr);
  }
  cairo_new_path(cr);
  cairo_restore(cr);
}

void draw_pdf(cairo_t* cr, const Text& t) {
  cairo_save(cr);
  cairo_select_font_face(cr, kFont, CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, t.size);
  cairo_text_extents_t e;
  cairo_text_extents(cr, t.text.c_str(), &e);
  const double shift = t.anchor == Anchor::start    ? 0
                       : t.anchor == Anchor::middle ? e.x_advance / 2
                                                    : e.x_advance;
  cairo_translate(cr, t.at.x, t.at.y);
  cairo_rotate(cr, -t.angle_deg * M_PI / 180);
  cairo_move_to(cr, -shift, 0);
  set_colour(cr, t.colour);
  cairo_show_text(cr, t.text.c_str());
  cairo_restore(cr);
}

cairo_status_t append_bytes(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

}  // namespace

std::string to_svg(const Drawing& d) {
  svg::Canvas c(d.width, d.height);
  c.physical_size(fmt::format("{:.2f}mm", d.width * kMmPerPt),
                  fmt::format("{:.2f}mm", d.height * kMmPerPt));
  if (!d.clips.empty()) {
    std::string defs = "<defs>";
    for (std::size_t i = 0; i < d.clips.size(); ++i) {
      const Box& b = d.clips[i];
      defs += fmt::format(
          R"(<clipPath id="clip{}"><rect x="{:.2f}" y="{:.2f}" width="{:.2f}" height="{:.2f}"/></clipPath>)",
          i, b.x0, b.y0, b.x1 - b.x0, b.y1 - b.y0);
    }
    c.raw(defs + "</defs>\n");
  }
  for (const auto& mark : d.marks) {
    if (const Shape* s = std::get_if<Shape>(&mark)) {
      const std::string extra = common_extra(s->role, s->clip);
      const std::string stroke = s->pen ? s->pen->colour : "none";
      const double width = s->pen ? s->pen->width : 0;
      const std::string dash = s->pen ? pen_extra(*s->pen) : "";
      if (s->closed) {
        const std::string fill = s->fill.empty() ? "none" : s->fill;
        const std::string opacity =
            s->fill_opacity < 1 ? fmt::format(R"( fill-opacity="{:.2f}")", s->fill_opacity) : "";
        c.polygon(points_text(s->points), fill, stroke, width, dash + opacity + extra);
      } else {
        c.polyline(points_text(s->points), stroke, width, dash + extra);
      }
    } else {
      const Text& t = std::get<Text>(mark);
      std::string extra = common_extra(t.role, -1);
      if (t.angle_deg != 0)
        extra += fmt::format(R"x( transform="rotate({:.2f} {:.2f} {:.2f})")x", -t.angle_deg, t.at.x,
                             t.at.y);
      c.text(t.at.x, t.at.y, t.text, t.size, t.colour, anchor_name(t.anchor), extra);
    }
  }
  return c.str();
}

std::string to_pdf(const Drawing& d) {
  std::string out;
  cairo_surface_t* surface =
      cairo_pdf_surface_create_for_stream(append_bytes, &out, d.width, d.height);
  cairo_pdf_surface_set_metadata(surface, CAIRO_PDF_METADATA_CREATOR, "footing");
  cairo_t* cr = cairo_create(surface);
  for (const auto& mark : d.marks) {
    if (const Shape* s = std::get_if<Shape>(&mark))
      draw_pdf(cr, d, *s);
    else
      draw_pdf(cr, std::get<Text>(mark));
  }
  cairo_show_page(cr);
  const cairo_status_t status = cairo_status(cr);
  cairo_destroy(cr);
  cairo_surface_finish(surface);
  const cairo_status_t finished = cairo_surface_status(surface);
  cairo_surface_destroy(surface);
  if (status != CAIRO_STATUS_SUCCESS || finished != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error(
        std::string("cairo: ") +
        cairo_status_to_string(status != CAIRO_STATUS_SUCCESS ? status : finished));
  return out;
}

}  // namespace footing::drawing
