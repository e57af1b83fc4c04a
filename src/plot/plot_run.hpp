// `boilcht plot OUT_DIR`: PNG plots of a run's time series into OUT_DIR/plots/, drawn by
// /usr/bin/python3 with matplotlib (Debian's python3-matplotlib).
#pragma once

#include <filesystem>

namespace boilcht {

// Throws InputError when OUT_DIR holds no timeseries.csv; returns the plotter's exit status
// (0: the PNGs are written, their paths printed on stdout).
int plot_run(const std::filesystem::path& run_dir);

}  // namespace boilcht
