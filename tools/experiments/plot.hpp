// Plots as SVG files, drawn by gnuplot (Debian's gnuplot-nox) from a script
// we generate with the data inline. Why gnuplot: a well-kept plotting tool
// from the distribution, run as a separate program, so the simulator links
// nothing for it and the figures can be restyled by editing one script.
//
// The file is written whole or not at all: gnuplot draws into a temporary
// file in the same folder, which is renamed only when gnuplot succeeded.
// Throws InputError naming the file when gnuplot is missing or fails.
#pragma once

#include <string>
#include <vector>

namespace courier {

// Draws `script` (gnuplot commands after `set terminal`/`set output`, which
// this function supplies) into the SVG file `path`, and keeps the whole
// script, data included, beside it as FILE.gp: `gnuplot FILE.gp` in that
// folder redraws it (edit the terminal line for PNG or PDF).
void write_svg_plot(const std::string& path, const std::string& script);

// An inline gnuplot data block `$name << EOD ... EOD` of rows of numbers.
std::string data_block(const std::string& name, const std::vector<std::vector<double>>& rows);

}  // namespace courier
