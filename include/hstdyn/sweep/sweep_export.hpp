#pragma once
// `hstdyn sweep export`: a finished sweep as one HDF5 data set of labelled windows (docs/datasets.md).

#include <string>

namespace hstdyn::sweep {

struct ExportOptions {
  std::string dir, out;
  std::string channels;  ///< comma-separated; empty: the sweep's summary channels
  double window_s = 1.0, hop_s = 1.0;
  bool force = false;
};

int cmd_sweep_export(const ExportOptions& options);

}  // namespace hstdyn::sweep
