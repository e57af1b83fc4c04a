#include "vtk_xml_file.hpp"

#include <vtkDataObject.h>
#include <vtkXMLWriter.h>

#include <fmt/format.h>

#include <stdexcept>

#include "atomic_file.hpp"

namespace boilcht::output {

void write_vtk_xml(vtkXMLWriter& writer, vtkDataObject* data, const std::filesystem::path& file) {
  writer.WriteToOutputStringOn();
  writer.SetInputData(data);
  writer.SetDataModeToAppended();
  writer.EncodeAppendedDataOff();
  writer.SetCompressorTypeToZLib();
  if (writer.Write() != 1) throw std::runtime_error(fmt::format("{}: VTK writer failed", file.string()));
  write_file_atomically(file, writer.GetOutputString());
}

}  // namespace boilcht::output
