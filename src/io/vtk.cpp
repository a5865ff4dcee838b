#include "io/vtk.hpp"

#include <fmt/format.h>

#include <iterator>
#include <string_view>

#include "core/atomic_file.hpp"

namespace hywave::io {

namespace {
// Each file is formed in memory and written whole (core/atomic_file.hpp): a full disk leaves
// no part of a field behind, and a reader never sees one.
void commit(const std::string& path, const fmt::memory_buffer& b) {
  write_file_atomic(path, std::string_view(b.data(), b.size()));
}
}  // namespace

void write_vtu(const std::string& path, const std::vector<VtuPiece>& pieces) {
  fmt::memory_buffer f;
  auto out = std::back_inserter(f);
  fmt::format_to(out, "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" "
                      "byte_order=\"LittleEndian\">\n<UnstructuredGrid>\n");
  for (const VtuPiece& p : pieces) {
    const std::size_t np = p.x.size();
    fmt::format_to(out, "<Piece NumberOfPoints=\"{}\" NumberOfCells=\"{}\">\n", np, p.cells.size());
    fmt::format_to(out, "<PointData>\n");
    for (const auto& [name, v] : p.point_data) {
      fmt::format_to(out, "<DataArray type=\"Float64\" Name=\"{}\" format=\"ascii\">\n", name);
      for (double x : v) fmt::format_to(out, "{:.9g} ", x);
      fmt::format_to(out, "\n</DataArray>\n");
    }
    fmt::format_to(out, "</PointData>\n<Points>\n<DataArray type=\"Float64\" NumberOfComponents=\"3\" "
                        "format=\"ascii\">\n");
    for (std::size_t i = 0; i < np; ++i) fmt::format_to(out, "{:.9g} 0 {:.9g}\n", p.x[i], p.z[i]);
    fmt::format_to(out, "</DataArray>\n</Points>\n<Cells>\n"
                        "<DataArray type=\"Int32\" Name=\"connectivity\" format=\"ascii\">\n");
    for (const auto& c : p.cells) {
      for (int i : c) fmt::format_to(out, "{} ", i);
      fmt::format_to(out, "\n");
    }
    fmt::format_to(out, "</DataArray>\n<DataArray type=\"Int32\" Name=\"offsets\" format=\"ascii\">\n");
    std::size_t off = 0;
    for (const auto& c : p.cells) fmt::format_to(out, "{} ", off += c.size());
    fmt::format_to(out, "\n</DataArray>\n<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n");
    for (const auto& c : p.cells) fmt::format_to(out, "{} ", c.size() == 4 ? 9 : c.size() == 2 ? 3 : 1);
    fmt::format_to(out, "\n</DataArray>\n</Cells>\n</Piece>\n");
  }
  fmt::format_to(out, "</UnstructuredGrid>\n</VTKFile>\n");
  commit(path, f);
}

void write_pvtu(const std::string& path, const std::vector<std::string>& pieces,
                const std::vector<std::string>& names) {
  fmt::memory_buffer f;
  auto out = std::back_inserter(f);
  fmt::format_to(out, "<?xml version=\"1.0\"?>\n<VTKFile type=\"PUnstructuredGrid\" version=\"0.1\" "
                      "byte_order=\"LittleEndian\">\n<PUnstructuredGrid GhostLevel=\"0\">\n<PPointData>\n");
  for (const auto& n : names) fmt::format_to(out, "<PDataArray type=\"Float64\" Name=\"{}\"/>\n", n);
  fmt::format_to(out, "</PPointData>\n<PPoints>\n<PDataArray type=\"Float64\" NumberOfComponents=\"3\"/>\n</PPoints>\n");
  for (const auto& p : pieces) fmt::format_to(out, "<Piece Source=\"{}\"/>\n", p);
  fmt::format_to(out, "</PUnstructuredGrid>\n</VTKFile>\n");
  commit(path, f);
}

void PvdCollection::restore(std::vector<std::pair<double, std::string>> entries) {
  entries_ = std::move(entries);
  write();
}

void PvdCollection::add(double time, const std::string& relative_file) {
  entries_.emplace_back(time, relative_file);
  write();
}

void PvdCollection::write() const {
  fmt::memory_buffer f;
  auto out = std::back_inserter(f);
  fmt::format_to(out, "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n<Collection>\n");
  for (const auto& [t, file] : entries_)
    fmt::format_to(out, "<DataSet timestep=\"{:.9g}\" group=\"\" part=\"0\" file=\"{}\"/>\n", t, file);
  fmt::format_to(out, "</Collection>\n</VTKFile>\n");
  commit(path_, f);
}

}  // namespace hywave::io
