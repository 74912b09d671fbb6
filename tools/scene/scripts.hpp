// The helper scripts bpm2d runs (plot_run.py, study_report.py) and how it runs them:
// found in share/bpm2d beside the binary (or the Python module), or at the install
// prefix, and started with an argument vector (no shell: a folder name is never
// interpreted). The same start serves the study's and the biaxial set's case processes.
#pragma once
#include <string>
#include <vector>

namespace bpm::cli {

// Full path of a tools script; empty when it is nowhere to be found.
// Looked for in $BPM2D_DATA_DIR, <binary>/../share/bpm2d, <library>/../share/bpm2d and
// the install prefix's share/bpm2d.
std::string find_tool_script(const std::string& name);

// The Python that runs the scripts (Debian's, with matplotlib and h5py).
std::string tool_python();

// Runs argv[0] with argv (searched on PATH), waits; returns its exit status (or -1 when
// it could not be started). quiet: its standard output goes to /dev/null.
int run_program(const std::vector<std::string>& argv, bool quiet);

// Starts argv[0] (a path) with argv, its standard output and error into the file `log`
// (created or truncated); returns its pid, or -1 when it could not be started. The
// caller waits for it.
int start_program(const std::vector<std::string>& argv, const std::string& log);

}  // namespace bpm::cli
