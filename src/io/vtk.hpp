#pragma once
// ParaView output: VTK XML unstructured grids (.vtu, ASCII) and a .pvd time collection.
// Each file is written whole or not at all; failures throw OutputError (core/error.hpp).
#include <string>
#include <utility>
#include <vector>

namespace hywave::io {

struct VtuPiece {
  std::vector<double> x, z;                 // point coordinates (y = 0)
  std::vector<std::vector<int>> cells;      // point indices; 4 = quad, 1 = vertex
  std::vector<std::pair<std::string, std::vector<double>>> point_data;
};

void write_vtu(const std::string& path, const std::vector<VtuPiece>& pieces);
// A parallel collection (.pvtu) of .vtu files (relative to it), each with the point data
// `names` (Float64): ParaView opens them as one data set (the ranks' pieces of the SPH).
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
