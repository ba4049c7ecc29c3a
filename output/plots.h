// The line styles of every plot vppsim draws (output/plots.cpp): the
// Okabe-Ito palette (Okabe and Ito, "Color Universal Design", 2008), whose
// eight colours stay distinguishable for the common forms of colour
// blindness, each with its own dash pattern and point type so that a grey
// print still tells the variants apart.
#pragma once

#include <string>
#include <vector>

namespace vppsim {

struct LineStyle {
  const char* colour;  // "#0072B2"
  const char* name;    // "blue"
  const char* dash;    // a gnuplot dash type: "1" solid, "(12,6)" dashes
  int point;           // a gnuplot point type
};

// The eight styles, in the order variants get them (the first variant is
// blue, the second vermillion, ...; yellow, the faintest on white, last).
const std::vector<LineStyle>& plotPalette();

// `set linetype k ...` for k = 1..8 and `set linetype cycle 8`: a plot's
// curve k uses `lt k` (plotLineType).
std::string paletteCommands();
// The line type of curve k (0-based) of a plot: 1..8, cycling.
int plotLineType(std::size_t k);

}  // namespace vppsim
