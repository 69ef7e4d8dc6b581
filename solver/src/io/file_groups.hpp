// The groups result files and state files share (/series, /snapshots/<k>),
// and how every file is written: to "<path>.tmp", then renamed, so a reader
// never sees half a file.
#pragma once

#include <hdf5.h>

#include <filesystem>
#include <string>

#include "../scene/output_paths.hpp"
#include "../triaxial/triaxial_driver.hpp"
#include "hdf5_file.hpp"

namespace triax {

template <class Write>
void write_atomically(const std::string& path, Write&& write) {
  const std::string tmp = path + ".tmp";
  claim_temporary(tmp);
  try {
    {
      h5::Handle f = h5::create_file(tmp);
      write(f.id());
    }
    check_replaceable(path);
    std::filesystem::rename(tmp, path);
  } catch (...) {
    std::error_code ignored;
    std::filesystem::remove(tmp, ignored);
    throw;
  }
}

void write_snapshot(hid_t parent, const std::string& name, const Snapshot& s);
Snapshot read_snapshot(hid_t parent, const std::string& name);
void write_series_group(hid_t file, const SeriesRecorder& series);

}  // namespace triax
