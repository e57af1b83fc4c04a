// The one way boilcht writes a VTK XML file: binary appended, zlib, serialised in memory and
// then written atomically (VTK's own file path writes in many small pieces).
#pragma once

#include <filesystem>

class vtkXMLWriter;
class vtkDataObject;

namespace boilcht::output {

void write_vtk_xml(vtkXMLWriter& writer, vtkDataObject* data, const std::filesystem::path& file);

}  // namespace boilcht::output
