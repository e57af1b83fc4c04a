// The plotting script of `boilcht plot` (src/plot/plot_timeseries.py), embedded at build time.
#pragma once

namespace boilcht {

extern const char* const plot_script;

}  // namespace boilcht
