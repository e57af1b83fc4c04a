#include "heater_frame.hpp"

#include <boilcht/heater/heater.hpp>

#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkRectilinearGrid.h>
#include <vtkXMLRectilinearGridWriter.h>

#include "vtk_xml_file.hpp"

namespace boilcht::output {

namespace {
// Named: VTK otherwise names an array by its address ("Array 0x55..."), and a frame would differ
// from run to run in that name alone.
vtkNew<vtkDoubleArray> coordinates(const char* name, const std::vector<double>& values, double shift) {
  vtkNew<vtkDoubleArray> a;
  a->SetName(name);
  a->SetNumberOfTuples(static_cast<vtkIdType>(values.size()));
  for (std::size_t k = 0; k < values.size(); ++k) a->SetValue(static_cast<vtkIdType>(k), values[k] + shift);
  return a;
}

void add_cell_array(vtkRectilinearGrid* grid, const char* name, const std::vector<double>& values) {
  vtkNew<vtkDoubleArray> a;
  a->SetName(name);
  a->SetNumberOfTuples(static_cast<vtkIdType>(values.size()));
  for (std::size_t k = 0; k < values.size(); ++k) a->SetValue(static_cast<vtkIdType>(k), values[k]);
  grid->GetCellData()->AddArray(a);
}
}  // namespace

void write_heater_frame(const std::filesystem::path& file, const heater::HeaterSolver& heater) {
  const heater::HeaterMesh& mesh = heater.mesh();
  const double top = mesh.y_faces_m.back();
  vtkNew<vtkRectilinearGrid> grid;
  grid->SetDimensions(mesh.nx + 1, mesh.ny + 1, 1);
  grid->SetXCoordinates(coordinates("x_m", mesh.x_faces_m, 0.0));
  grid->SetYCoordinates(coordinates("y_m", mesh.y_faces_m, -top));
  grid->SetZCoordinates(coordinates("z_m", {0.0}, 0.0));
  // VTK orders cells x fastest, then y: the heater's cell(i, j) = j * nx + i is the same order.
  add_cell_array(grid, "temperature_K", heater.temperature());
  add_cell_array(grid, "power_density_W_m3", heater.cell_power_density(heater.time()));
  add_cell_array(grid, "conductivity_W_mK", heater.cell_conductivity());
  vtkNew<vtkIntArray> layer;
  layer->SetName("layer");
  const std::vector<int> layers = heater.cell_layer();
  layer->SetNumberOfTuples(static_cast<vtkIdType>(layers.size()));
  for (std::size_t k = 0; k < layers.size(); ++k) layer->SetValue(static_cast<vtkIdType>(k), layers[k]);
  grid->GetCellData()->AddArray(layer);

  vtkNew<vtkXMLRectilinearGridWriter> writer;
  write_vtk_xml(*writer, grid, file);
}

}  // namespace boilcht::output
