// result.xdmf: an XDMF 3 description of the frames in result.h5, so ParaView and VisIt open the
// whole time series directly (a Temporal collection of Polyvertex grids, one per frame).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "server/results/hdf5_writer.h"

namespace slopesph::results {

// `hdf5_file_name` is referenced as written (relative: the two files travel together).
std::string xdmf_document(const std::string& hdf5_file_name, std::size_t particle_count,
                          const std::vector<FrameRecord>& frames);

// Writes the document to `xdmf_path` through a temporary name.
void write_xdmf(const std::filesystem::path& xdmf_path, const std::string& hdf5_file_name,
                std::size_t particle_count, const std::vector<FrameRecord>& frames);

}  // namespace slopesph::results
