#pragma once
// Walks a YAML case tree key by key and collects located diagnostics, so that every
// problem of a file is reported at once. A Reader owns the diagnostics of one
// document; a MapReader reads one map of it and records which keys were asked for:
// keys present but never asked for are reported as unknown (with "did you mean").
#include <yaml-cpp/yaml.h>

#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "io/choices.hpp"

namespace hywave::io {

// Allowed range of a number: Bounds::gt(0), Bounds::ge(1), Bounds::in(0, 1, true, false)
// for (0, 1]. Default: anything finite.
struct Bounds {
  std::optional<double> lo, hi;
  bool lo_open = false, hi_open = false;
  static Bounds gt(double v) { return {v, std::nullopt, true, false}; }
  static Bounds ge(double v) { return {v, std::nullopt, false, false}; }
  static Bounds in(double lo, double hi, bool lo_open = false, bool hi_open = false) {
    return {lo, hi, lo_open, hi_open};
  }
  // "" when v is allowed, else e.g. "must be > 0, got -0.5" or "must be in (0, 1], got 2".
  std::string violation(double v) const;
};

// Dotted key paths: key_path("fnpf", "order") == "fnpf.order",
// index_path("fnpf.domains", 0) == "fnpf.domains[0]", key_path("", "name") == "name".
std::string key_path(const std::string& parent, const std::string& key);
std::string index_path(const std::string& parent, std::size_t i);

// 'abc', a map, a list, an empty value: what a node is, for "expected ..., got X".
std::string describe(const YAML::Node& node);

class MapReader;

class Reader {
 public:
  Reader(std::string file, YAML::Node root);
  Reader(const Reader&) = delete;
  Reader& operator=(const Reader&) = delete;

  MapReader root();
  const std::string& file() const { return file_; }

  // Records a problem at a node's mark (1-based line and column in the diagnostic).
  void error(const YAML::Mark& mark, const std::string& key, const std::string& message);
  // Records a problem at the node of `key` (a path as key_path builds it), or at its
  // nearest ancestor present in the tree.
  void error(const std::string& key, const std::string& message);
  // The node at `key`, or an undefined node.
  YAML::Node find(const std::string& key) const;
  // No problem recorded so far at `path` or below it.
  bool clean(const std::string& path) const;
  // Reports the keys of every map read that were never asked for.
  void report_unknown_keys();

  std::vector<Diagnostic>& diagnostics() { return diags_; }

 private:
  friend class MapReader;
  struct Entry {
    std::string name;
    YAML::Node key, value;
  };
  struct MapRecord {
    std::vector<Entry> entries;      // file order, duplicates dropped (and reported)
    std::vector<std::string> asked;  // in the order asked
  };
  MapRecord& record(const std::string& path, const YAML::Node& node);

  std::string file_;
  YAML::Node root_;
  std::vector<Diagnostic> diags_;
  std::map<std::string, MapRecord> maps_;
};

// Reads one map (a null node reads as an empty map). Getters leave `out` unchanged
// when the key is absent or its value is invalid (then a diagnostic is recorded) and
// return true only when a valid value was stored.
class MapReader {
 public:
  // `mark` locates the map in messages; default the node's own (pass the key's mark for
  // an empty value, whose own mark is wherever the next token is).
  MapReader(Reader& reader, const YAML::Node& node, std::string path,
            const YAML::Mark& mark = YAML::Mark::null_mark());

  const std::string& path() const { return path_; }
  std::string path(const std::string& key) const { return key_path(path_, key); }
  YAML::Mark mark() const { return mark_; }
  Reader& reader() { return *reader_; }

  // Asks for `key` (it is then a known key) and tells whether it is present.
  bool has(const std::string& key);
  // The value node of `key` (asked), or an undefined node when absent.
  YAML::Node get(const std::string& key);

  bool number(const std::string& key, double& out, const Bounds& b = {}, bool required = false);
  // The same into an optional (empty: not given), which keeps its value otherwise.
  bool number(const std::string& key, std::optional<double>& out, const Bounds& b = {},
              bool required = false) {
    double v = out.value_or(0.0);
    if (!number(key, v, b, required)) return false;
    out = v;
    return true;
  }
  bool integer(const std::string& key, int& out, const Bounds& b = {}, bool required = false);
  bool integer(const std::string& key, long long& out, const Bounds& b = {},
               bool required = false);
  bool text(const std::string& key, std::string& out, bool required = false);
  // One of `choices`; `what` names it in messages ("not a valid <what>"), default the key.
  bool choice(const std::string& key, std::string& out, const std::vector<std::string>& choices,
              bool required = false, const std::string& what = "");
  // One of an enum's words (io/choices.hpp): the value stored in out.
  template <class E>
  bool choice(const std::string& key, E& out, bool required = false, const std::string& what = "") {
    std::string word(word_of(out));
    if (!choice(key, word, words_of<E>(), required, what)) return false;
    return value_of(word, out);
  }
  // true | false
  bool flag(const std::string& key, bool& out, const std::string& what = "");
  // A number, or the word `keyword` (dt: auto), which stores an empty optional.
  bool number_or(const std::string& key, std::optional<double>& out, const std::string& keyword,
                 const Bounds& b = {});
  // A sub-map; nullopt when absent (reported when required) or not a map (reported).
  std::optional<MapReader> map(const std::string& key, bool required = false);
  // A list of maps; `what` describes an element in messages, e.g. "{x_min, x_max}".
  std::vector<MapReader> maps(const std::string& key, const std::string& what,
                              bool required = false);
  // A list of [a, b] number pairs (bathymetry points, damping zones as pairs).
  bool pairs(const std::string& key, std::vector<std::array<double, 2>>& out,
             bool required = false);

  // Records a problem at the value of `key` (or at this map when the key is absent).
  void error(const std::string& key, const std::string& message);
  void missing(const std::string& key);

 private:
  std::optional<double> to_number(const YAML::Node& n, const std::string& path,
                                  const Bounds& b, const YAML::Mark& mark);
  // Where to report a problem with `key`: its value, its key when the value is empty,
  // this map when the key is absent.
  YAML::Mark mark_of(const std::string& key);
  Reader* reader_;
  YAML::Node node_;
  std::string path_;
  YAML::Mark mark_;
  Reader::MapRecord* record_;
};

}  // namespace hywave::io
