#include "pvd_collection.hpp"

#include <fmt/format.h>

#include "atomic_file.hpp"

namespace boilcht::output {

void PvdCollection::add_frame(double time_s, const std::string& relative_frame) {
  entries_.emplace_back(time_s, relative_frame);
  std::string xml = "<?xml version=\"1.0\"?>\n"
                    "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
                    "  <Collection>\n";
  for (const auto& [t, name] : entries_) {
    xml += fmt::format("    <DataSet timestep=\"{:.17g}\" group=\"\" part=\"0\" file=\"{}\"/>\n", t, name);
  }
  xml += "  </Collection>\n</VTKFile>\n";
  write_file_atomically(file_, xml);
}

}  // namespace boilcht::output
