// A small SVG writer: the figures build their drawings from these calls.
#pragma once

#include <fmt/format.h>

#include <string>

namespace footing::svg {

/// Text safe inside an SVG or HTML element.
std::string escape(const std::string& s);

class Canvas {
 public:
  Canvas(double width, double height);
  void line(double x1, double y1, double x2, double y2, const std::string& stroke, double width,
            const std::string& extra = "");
  void polyline(const std::string& points, const std::string& stroke, double width,
                const std::string& extra = "");
  void polygon(const std::string& points, const std::string& fill, const std::string& stroke,
               double width, const std::string& extra = "");
  void circle(double cx, double cy, double r, const std::string& fill, const std::string& stroke,
              double width);
  void rect(double x, double y, double w, double h, const std::string& fill,
            const std::string& stroke, double width, const std::string& extra = "");
  void path(const std::string& d, const std::string& fill, const std::string& stroke, double width,
            const std::string& extra = "");
  void text(double x, double y, const std::string& s, double size, const std::string& fill = "#222",
            const std::string& anchor = "start", const std::string& extra = "");
  /// An arrow from (x1, y1) to (x2, y2) with a filled head.
  void arrow(double x1, double y1, double x2, double y2, const std::string& colour, double width);
  void raw(const std::string& s) { body_ += s; }
  /// The size the document declares (e.g. "89mm"), in place of the view box's numbers as px.
  void physical_size(std::string width, std::string height) {
    width_attr_ = std::move(width), height_attr_ = std::move(height);
  }
  std::string str() const;

 private:
  double w_, h_;
  std::string body_, width_attr_, height_attr_;
};

}  // namespace footing::svg
