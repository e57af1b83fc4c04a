#include "fluid_frame.hpp"

#include <boilcht/fluid/particles.hpp>

#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataWriter.h>

#include <type_traits>

#include "vtk_xml_file.hpp"

namespace boilcht::output {

namespace {

// One point-data array of VTK type Array (vtkDoubleArray, vtkIntArray) from any numeric vector.
template <class Array, class Values>
void add_array(vtkPolyData* poly, const char* name, const Values& values) {
  vtkNew<Array> a;
  a->SetName(name);
  a->SetNumberOfTuples(static_cast<vtkIdType>(values.size()));
  for (std::size_t k = 0; k < values.size(); ++k) {
    a->SetValue(static_cast<vtkIdType>(k), static_cast<typename Array::ValueType>(values[k]));
  }
  poly->GetPointData()->AddArray(a);
}

}  // namespace

void write_fluid_frame(const std::filesystem::path& file, const fluid::ParticleSet& p,
                       const FluidMotionArrays& motion) {
  const auto n = static_cast<vtkIdType>(p.size());
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(n);
  vtkNew<vtkCellArray> vertices;
  vertices->AllocateExact(n, n);
  vtkNew<vtkDoubleArray> velocity, displacement, courant;
  velocity->SetName("velocity_m_s");
  velocity->SetNumberOfComponents(3);
  velocity->SetNumberOfTuples(n);
  displacement->SetName("displacement_m");
  displacement->SetNumberOfComponents(3);
  displacement->SetNumberOfTuples(n);
  courant->SetName("courant");
  courant->SetNumberOfTuples(n);
  auto value = [](std::span<const double> a, std::size_t i) { return i < a.size() ? a[i] : 0.0; };
  for (vtkIdType k = 0; k < n; ++k) {
    const auto i = static_cast<std::size_t>(k);
    points->SetPoint(k, p.x[i], p.y[i], 0.0);
    vertices->InsertNextCell(1, &k);
    velocity->SetTuple3(k, p.u[i], p.v[i], 0.0);
    displacement->SetTuple3(k, value(motion.displacement_x_m, i), value(motion.displacement_y_m, i), 0.0);
    courant->SetValue(k, value(motion.courant, i));
  }
  vtkNew<vtkPolyData> poly;
  poly->SetPoints(points);
  poly->SetVerts(vertices);
  poly->GetPointData()->AddArray(velocity);
  // Every field the particle registry marks for frames, under its own name (interface.md).
  p.for_each_field([&](const fluid::FieldInfo& f, const auto& values) {
    if (!f.in_frames) return;
    using T = typename std::decay_t<decltype(values)>::value_type;
    if constexpr (std::is_floating_point_v<T>)
      add_array<vtkDoubleArray>(poly, f.name, values);
    else
      add_array<vtkIntArray>(poly, f.name, values);
  });
  poly->GetPointData()->AddArray(displacement);
  poly->GetPointData()->AddArray(courant);

  vtkNew<vtkXMLPolyDataWriter> writer;
  write_vtk_xml(*writer, poly, file);
}

}  // namespace boilcht::output
