#pragma once
// ParaView output: VTK XML unstructured grids (.vtu, binary or ASCII) and a .pvd time
// collection. Each file is written whole or not at all; failures throw OutputError
// (core/error.hpp).
#include <string>
#include <utility>
#include <vector>

namespace hywave::io {

struct VtuPiece {
  std::vector<double> x, z;                 // point coordinates (y = 0)
  std::vector<std::vector<int>> cells;      // point indices; 4 = quad, 1 = vertex
  std::vector<std::pair<std::string, std::vector<double>>> point_data;
};

// How a .vtu holds its arrays (output.fields_format). binary: VTK XML's appended raw data
// (VTKFile version 1.0, header_type UInt64): after </UnstructuredGrid>, an
// <AppendedData encoding="raw"> whose '_' is followed, for each DataArray in the order
// written, by its size in bytes (UInt64) and its values, little-endian; a DataArray's offset
// counts from the byte after the '_' to its size. The values are the doubles' own bits,
// 8 bytes each. ascii: text to 9 significant digits (%.9g), up to 16 characters a value.
enum class VtuFormat { binary, ascii };

// Points Float64 (x, 0, z), point data Float64, cells' connectivity and offsets Int32, their
// types UInt8 (VTK_VERTEX 1, VTK_LINE 3, VTK_QUAD 9), in either format.
void write_vtu(const std::string& path, const std::vector<VtuPiece>& pieces, VtuFormat format);
// A parallel collection (.pvtu) of .vtu files (relative to it), each with the point data
// `names` (Float64): ParaView opens them as one data set (the ranks' pieces of the SPH).
// It holds no data: the pieces' types, the same in both formats, are all it lists.
void write_pvtu(const std::string& path, const std::vector<std::string>& pieces,
                const std::vector<std::string>& names);

// Keeps the list of (time, file) and rewrites the .pvd after each addition, so a run
// that stops early still leaves a readable collection.
class PvdCollection {
 public:
  explicit PvdCollection(std::string path) : path_(std::move(path)) {}
  void add(double time, const std::string& relative_file);
  // The collection's data sets (time, file), and a collection resumed with them (rewrites
  // the .pvd file)
  const std::vector<std::pair<double, std::string>>& entries() const { return entries_; }
  void restore(std::vector<std::pair<double, std::string>> entries);

 private:
  void write() const;
  std::string path_;
  std::vector<std::pair<double, std::string>> entries_;
};

}  // namespace hywave::io
