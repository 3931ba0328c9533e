// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 The FlowRep developers.
#ifndef CGAL_FLOWREP_INTERNAL_REGION_COLOUR_H
#define CGAL_FLOWREP_INTERNAL_REGION_COLOUR_H

// The region colours of the outputs: the faces of `regions.ply` (IO/write_network.h)
// and the filled regions of the SVG drawings (IO/render_svg.h) use the same sequence.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>

namespace CGAL {
namespace FlowRep {
namespace internal {

/// A deterministic, well-spread colour for the k-th region (golden-ratio hue sequence).
inline std::array<unsigned char, 3> region_colour(std::size_t k)
{
  const double golden = 0.6180339887498949;
  double hue = std::fmod(0.11 + double(k % 1000003) * golden, 1.0);
  const double s = (k / 3) % 2 == 0 ? 0.55 : 0.40;
  const double v = (k / 2) % 2 == 0 ? 0.95 : 0.80;
  const double h6 = hue * 6.0;
  const int sector = int(h6) % 6;
  const double f = h6 - std::floor(h6);
  const double p = v * (1 - s), q = v * (1 - s * f), t = v * (1 - s * (1 - f));
  double r = v, g = t, b = p;
  switch(sector) {
    case 0: r = v; g = t; b = p; break;
    case 1: r = q; g = v; b = p; break;
    case 2: r = p; g = v; b = t; break;
    case 3: r = p; g = q; b = v; break;
    case 4: r = t; g = p; b = v; break;
    default: r = v; g = p; b = q; break;
  }
  auto byte = [](double x) { return static_cast<unsigned char>(std::lround(std::clamp(x, 0.0, 1.0) * 255.0)); };
  return {{byte(r), byte(g), byte(b)}};
}

} // namespace internal
} // namespace FlowRep
} // namespace CGAL

#endif // CGAL_FLOWREP_INTERNAL_REGION_COLOUR_H
