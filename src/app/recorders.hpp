#pragma once
// A run's outputs as recorders, each sampled by the run's schedule and each writing whole
// rows: the CSVs (gauges, theory, probes, energy, open_boundary) and the fields (VTU +
// .pvd). On resume a CSV is cut back to its extent at the checkpoint and appended to, so
// that no row is missing or written twice.
#include <cstdint>
#include <fstream>
#include <functional>
#include <memory>
#include <ostream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace hywave {

using Extents = std::vector<std::pair<std::string, std::uint64_t>>;  // file name, bytes

class CsvRecorder {
 public:
  using Row = std::function<void(std::ostream&, double t)>;  // one row at t, with its "\n"
  // DIR/name with `header` (fresh), or cut back to its extent in `resume` (throws
  // InputError when the file is missing or shorter than at the checkpoint). Not `active`
  // (an MPI rank other than 0): the rows are formed, for the ranks' collective sums in
  // them, and no file is touched.
  CsvRecorder(const std::string& dir, std::string name, const std::string& header, Row row,
              const Extents* resume, bool active = true);
  void sample(double t) {
    if (!active_) {
      scratch_.str("");
      row_(scratch_, t);
      return;
    }
    row_(f_, t);
    check();
  }
  void flush() {
    if (!active_) return;
    f_.flush();
    check();
  }
  std::pair<std::string, std::uint64_t> extent();  // after a flush

  // Resume: each file of `resume` is there and at least as long as its extent (else
  // InputError, before any file is cut)
  static void check_extents(const std::string& dir, const Extents& resume);

 private:
  void check();  // throws when a write failed (disk full, I/O error)
  std::string name_, path_;
  std::ofstream f_;
  Row row_;
  bool active_ = true;
  std::ostringstream scratch_;
};

class CsvRecorders {
 public:
  void add(std::unique_ptr<CsvRecorder> r) { list_.push_back(std::move(r)); }
  void sample(double t) {
    for (auto& r : list_) r->sample(t);
  }
  void flush() {
    for (auto& r : list_) r->flush();
  }
  Extents extents() {
    Extents e;
    for (auto& r : list_) e.push_back(r->extent());
    return e;
  }

 private:
  std::vector<std::unique_ptr<CsvRecorder>> list_;
};

}  // namespace hywave
