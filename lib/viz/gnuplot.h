#pragma once
// Running gnuplot headless (Debian's gnuplot-nox: terminals pngcairo and
// svg). A script is written into a fresh temporary folder, gnuplot renders
// into that folder, and the picture is then written to its target with
// tg::write_file_atomically: it appears whole or not at all.

#include <string>

namespace tg {

// The `set terminal` arguments for a picture file: "pngcairo ..." for
// *.png (and "-"), "svg ..." for *.svg. InputError for other extensions.
std::string terminal_for(const std::string& output_path, int width, int height);

// Runs `gnuplot` (a name looked up in PATH, or a path) on `script`, whose
// `set output` must name kGnuplotOutputName (gnuplot_output_placeholder()),
// and writes what gnuplot rendered to output_path ("-" = stdout). Throws
// WorkError with gnuplot's first error line when it fails or writes nothing.
void run_gnuplot(const std::string& script, const std::string& output_path, const std::string& gnuplot);

// The file name a script must pass to `set output`: run_gnuplot runs gnuplot
// in its temporary folder, where this relative name is the picture.
const std::string& gnuplot_output_placeholder();

}  // namespace tg
