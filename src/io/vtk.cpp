#include "io/vtk.hpp"

#include <fmt/format.h>

#include <fstream>
#include <stdexcept>

namespace hywave::io {

namespace {
std::ofstream open_out(const std::string& path) {
  std::ofstream f(path);
  if (!f) throw std::runtime_error("cannot write " + path + " (is the output directory writable?)");
  return f;
}
}  // namespace

void write_vtu(const std::string& path, const std::vector<VtuPiece>& pieces) {
  std::ofstream f = open_out(path);
  f << "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" "
       "byte_order=\"LittleEndian\">\n<UnstructuredGrid>\n";
  for (const VtuPiece& p : pieces) {
    const std::size_t np = p.x.size();
    f << fmt::format("<Piece NumberOfPoints=\"{}\" NumberOfCells=\"{}\">\n", np, p.cells.size());
    f << "<PointData>\n";
    for (const auto& [name, v] : p.point_data) {
      f << fmt::format("<DataArray type=\"Float64\" Name=\"{}\" format=\"ascii\">\n", name);
      for (double x : v) f << fmt::format("{:.9g} ", x);
      f << "\n</DataArray>\n";
    }
    f << "</PointData>\n<Points>\n<DataArray type=\"Float64\" NumberOfComponents=\"3\" "
         "format=\"ascii\">\n";
    for (std::size_t i = 0; i < np; ++i) f << fmt::format("{:.9g} 0 {:.9g}\n", p.x[i], p.z[i]);
    f << "</DataArray>\n</Points>\n<Cells>\n"
         "<DataArray type=\"Int32\" Name=\"connectivity\" format=\"ascii\">\n";
    for (const auto& c : p.cells) {
      for (int i : c) f << i << ' ';
      f << '\n';
    }
    f << "</DataArray>\n<DataArray type=\"Int32\" Name=\"offsets\" format=\"ascii\">\n";
    std::size_t off = 0;
    for (const auto& c : p.cells) f << (off += c.size()) << ' ';
    f << "\n</DataArray>\n<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n";
    for (const auto& c : p.cells) f << (c.size() == 4 ? 9 : c.size() == 2 ? 3 : 1) << ' ';
    f << "\n</DataArray>\n</Cells>\n</Piece>\n";
  }
  f << "</UnstructuredGrid>\n</VTKFile>\n";
}

void write_pvtu(const std::string& path, const std::vector<std::string>& pieces,
                const std::vector<std::string>& names) {
  std::ofstream f = open_out(path);
  f << "<?xml version=\"1.0\"?>\n<VTKFile type=\"PUnstructuredGrid\" version=\"0.1\" "
       "byte_order=\"LittleEndian\">\n<PUnstructuredGrid GhostLevel=\"0\">\n<PPointData>\n";
  for (const auto& n : names) f << fmt::format("<PDataArray type=\"Float64\" Name=\"{}\"/>\n", n);
  f << "</PPointData>\n<PPoints>\n<PDataArray type=\"Float64\" NumberOfComponents=\"3\"/>\n</PPoints>\n";
  for (const auto& p : pieces) f << fmt::format("<Piece Source=\"{}\"/>\n", p);
  f << "</PUnstructuredGrid>\n</VTKFile>\n";
  if (!f) throw std::runtime_error("cannot write " + path);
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
  std::ofstream f = open_out(path_);
  f << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n<Collection>\n";
  for (const auto& [t, file] : entries_)
    f << fmt::format("<DataSet timestep=\"{:.9g}\" group=\"\" part=\"0\" file=\"{}\"/>\n", t, file);
  f << "</Collection>\n</VTKFile>\n";
}

}  // namespace hywave::io
