#include "tools/ais/density_svg.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "tools/text/svg.hpp"

namespace forehand::aistools {

// Light yellow -> orange -> dark red, u in [0, 1].
std::string density_colour(double u) {
  const double r = 255 - 120 * u, g = 240 - 230 * std::pow(u, 0.7), b = 160 - 150 * u;
  char buf[16];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", static_cast<int>(std::clamp(r, 0.0, 255.0)), static_cast<int>(std::clamp(g, 0.0, 255.0)),
                static_cast<int>(std::clamp(b, 0.0, 255.0)));
  return buf;
}

void write_density_svg(std::ostream& out, const ais::DensityGrid& g, const ais::LatLon& origin, const SvgOptions& o) {
  const int nx = std::max(g.nx, 1), ny = std::max(g.ny, 1);
  const double px = std::max(1.0, std::floor(o.max_px / static_cast<double>(std::max(nx, ny))));
  const double w = nx * px, h = ny * px, margin = 50, legend = 140;
  const double peak = g.peak();
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%.0f\" height=\"%.0f\" viewBox=\"0 0 %.0f %.0f\" "
                "font-family=\"Liberation Sans, Arial, sans-serif\" font-size=\"12\">\n",
                w + 2 * margin + legend, h + 2 * margin + 20, w + 2 * margin + legend, h + 2 * margin + 20);
  out << buf << "<rect width=\"100%\" height=\"100%\" fill=\"#ffffff\"/>\n";
  std::snprintf(buf, sizeof buf, "<text x=\"%.0f\" y=\"22\" font-size=\"14\">%s</text>\n", margin, tools::text::xml_escape(o.title).c_str());
  out << buf;
  std::snprintf(buf, sizeof buf, "<rect x=\"%.0f\" y=\"%.0f\" width=\"%.0f\" height=\"%.0f\" fill=\"#eef4fa\" stroke=\"#888\"/>\n", margin, margin,
                w, h);
  out << buf;
  // Cells, north up: row iy = 0 (south) at the bottom.
  for (int iy = 0; iy < g.ny; ++iy) {
    for (int ix = 0; ix < g.nx; ++ix) {
      const double v = g.at(ix, iy);
      if (v <= 0) continue;
      const double u = peak > 1 ? std::log1p(v) / std::log1p(peak) : 1.0;
      std::snprintf(buf, sizeof buf, "<rect x=\"%.1f\" y=\"%.1f\" width=\"%.1f\" height=\"%.1f\" fill=\"%s\"><title>%.0f vessel-s</title></rect>\n",
                    margin + ix * px, margin + (g.ny - 1 - iy) * px, px, px, density_colour(u).c_str(), v);
      out << buf;
    }
  }
  // The origin, when inside the map.
  const double ox = margin + (0 - g.x0) / g.cell * px, oy = margin + h - (0 - g.y0) / g.cell * px;
  if (ox >= margin && ox <= margin + w && oy >= margin && oy <= margin + h) {
    std::snprintf(buf, sizeof buf, "<path d=\"M%.1f %.1fh10M%.1f %.1fv10\" stroke=\"#1f4e79\" stroke-width=\"1.5\"/>\n", ox - 5, oy, ox, oy - 5);
    out << buf;
  }
  // Scale bar and the frame.
  const double span = g.nx * g.cell, bar = tools::text::nice_step(span, 5), bar_px = bar / g.cell * px;
  std::snprintf(buf, sizeof buf,
                "<path d=\"M%.0f %.0fh%.1f\" stroke=\"#000\" stroke-width=\"3\"/><text x=\"%.0f\" y=\"%.0f\">%g m</text>\n", margin,
                margin + h + 18, bar_px, margin + bar_px + 6, margin + h + 22, bar);
  out << buf;
  std::snprintf(buf, sizeof buf,
                "<text x=\"%.0f\" y=\"%.0f\" fill=\"#444\">cell %g m; origin %.5f, %.5f (+); x %.0f..%.0f m, y %.0f..%.0f m; north up</text>\n",
                margin, margin + h + 40, g.cell, origin.lat, origin.lon, g.x0, g.x0 + g.nx * g.cell, g.y0, g.y0 + g.ny * g.cell);
  out << buf;
  // Legend: log scale from 1 vessel-second to the peak.
  const double lx = margin + w + 30;
  std::snprintf(buf, sizeof buf, "<text x=\"%.0f\" y=\"%.0f\">vessel-seconds</text>\n", lx, margin - 8);
  out << buf;
  for (int k = 0; k <= 10; ++k) {
    const double u = 1 - k / 10.0;
    std::snprintf(buf, sizeof buf, "<rect x=\"%.0f\" y=\"%.1f\" width=\"18\" height=\"%.1f\" fill=\"%s\"/>\n", lx, margin + k * h / 11.0, h / 11.0 + 0.5,
                  density_colour(u).c_str());
    out << buf;
    if (k % 5 == 0) {
      const double v = std::expm1(u * std::log1p(std::max(peak, 1.0)));
      std::snprintf(buf, sizeof buf, "<text x=\"%.0f\" y=\"%.1f\">%.0f</text>\n", lx + 24, margin + k * h / 11.0 + 12, v);
      out << buf;
    }
  }
  out << "</svg>\n";
}

}  // namespace forehand::aistools
