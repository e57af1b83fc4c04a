#include "fluid_frame.hpp"

#include <boilcht/fluid/particles.hpp>

#include <vtkCellArray.h>
#include <vtkFieldData.h>
#include <vtkDoubleArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>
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

static_assert(static_cast<int>(fluid::Kind::fluid) == 0 && static_cast<int>(fluid::Kind::wall) == 1 &&
                  static_cast<int>(fluid::Kind::dummy) == 2 && static_cast<int>(fluid::Phase::liquid) == 0 &&
                  static_cast<int>(fluid::Phase::vapour) == 1,
              "the legends below name the codes of boilcht/fluid/particles.hpp");

void add_legend(vtkPolyData* poly, const char* name, std::initializer_list<const char*> entries) {
  vtkNew<vtkStringArray> a;
  a->SetName(name);
  for (const char* e : entries) a->InsertNextValue(e);
  poly->GetFieldData()->AddArray(a);
}

}  // namespace

void write_fluid_frame(const std::filesystem::path& file, const fluid::ParticleSet& p,
                       const FluidMotionArrays& motion) {
  const auto n = static_cast<vtkIdType>(p.size());
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(n);
  // Only fluid particles get a vertex cell: every cell-based view (Surface, Points) then shows the
  // fluid alone, and the wall and dummy layers below y = 0 do not paint over the heater. They stay
  // points of the data set (interface.md: every particle is a point), kind 1 and 2.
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
    if (p.kind[i] == fluid::Kind::fluid) vertices->InsertNextCell(1, &k);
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
  // What the integer codes mean, in the file itself (field data).
  add_legend(poly, "kind_values", {"0 fluid", "1 wall", "2 dummy"});
  add_legend(poly, "phase_values", {"0 liquid", "1 vapour"});

  vtkNew<vtkXMLPolyDataWriter> writer;
  write_vtk_xml(*writer, poly, file);
}

}  // namespace boilcht::output
