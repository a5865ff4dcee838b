#include "io/yaml_reader.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>

#include "io/suggest.hpp"

namespace hywave::io {

namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return {};
  const auto e = s.find_last_not_of(" \t");
  return s.substr(b, e - b + 1);
}

// Plain decimal numbers as YAML writes them: 1, -0.5, +2, 1.0e-8.
std::optional<double> parse_double(const std::string& text) {
  std::string s = trim(text);
  if (!s.empty() && s[0] == '+') s.erase(0, 1);
  if (s.empty()) return std::nullopt;
  double v = 0.0;
  const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || p != s.data() + s.size()) return std::nullopt;
  return v;
}

std::optional<long long> parse_integer(const std::string& text) {
  std::string s = trim(text);
  if (!s.empty() && s[0] == '+') s.erase(0, 1);
  if (s.empty()) return std::nullopt;
  long long v = 0;
  const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || p != s.data() + s.size()) return std::nullopt;
  return v;
}

bool starts_with_path(const std::string& key, const std::string& path) {
  if (path.empty()) return true;
  if (key.size() < path.size() || key.compare(0, path.size(), path) != 0) return false;
  return key.size() == path.size() || key[path.size()] == '.' || key[path.size()] == '[';
}

// "fnpf.domains[0].nx" -> {"fnpf", "domains", "[0]", "nx"}
std::vector<std::string> split_path(const std::string& path) {
  std::vector<std::string> segs;
  std::string cur;
  for (std::size_t i = 0; i < path.size(); ++i) {
    const char c = path[i];
    if (c == '.' || c == '[') {
      if (!cur.empty()) segs.push_back(cur);
      cur.clear();
      if (c == '[') {
        const auto close = path.find(']', i);
        if (close == std::string::npos) break;
        segs.push_back(path.substr(i, close - i + 1));
        i = close;
      }
    } else {
      cur += c;
    }
  }
  if (!cur.empty()) segs.push_back(cur);
  return segs;
}

// Child of a map or list by path segment, without creating anything. `where` gets
// the mark to report it at: the value's, or the key's when the value is empty (the
// mark of an empty value is wherever the next token happens to be).
YAML::Node child(const YAML::Node& n, const std::string& seg, YAML::Mark* where = nullptr) {
  if (!seg.empty() && seg.front() == '[') {
    if (!n.IsSequence()) return YAML::Node(YAML::NodeType::Undefined);
    const auto i = parse_integer(seg.substr(1, seg.size() - 2));
    if (!i || *i < 0 || static_cast<std::size_t>(*i) >= n.size())
      return YAML::Node(YAML::NodeType::Undefined);
    const YAML::Node e = n[static_cast<std::size_t>(*i)];
    if (where) *where = e.Mark();
    return e;
  }
  if (!n.IsMap()) return YAML::Node(YAML::NodeType::Undefined);
  for (auto it = n.begin(); it != n.end(); ++it) {
    if (it->first.IsScalar() && it->first.Scalar() == seg) {
      if (where) *where = it->second.IsNull() ? it->first.Mark() : it->second.Mark();
      return it->second;
    }
  }
  return YAML::Node(YAML::NodeType::Undefined);
}

std::string fmt_num(double v) { return fmt::format("{}", v); }

}  // namespace

std::string Bounds::violation(double v) const {
  const bool lo_ok = !lo || (lo_open ? v > *lo : v >= *lo);
  const bool hi_ok = !hi || (hi_open ? v < *hi : v <= *hi);
  if (lo_ok && hi_ok) return {};
  if (lo && hi)
    return fmt::format("must be in {}{}, {}{}, got {}", lo_open ? '(' : '[', fmt_num(*lo),
                       fmt_num(*hi), hi_open ? ')' : ']', fmt_num(v));
  if (lo) return fmt::format("must be {} {}, got {}", lo_open ? ">" : "≥", fmt_num(*lo), fmt_num(v));
  return fmt::format("must be {} {}, got {}", hi_open ? "<" : "≤", fmt_num(*hi), fmt_num(v));
}

std::string key_path(const std::string& parent, const std::string& key) {
  return parent.empty() ? key : parent + "." + key;
}

std::string index_path(const std::string& parent, std::size_t i) {
  return fmt::format("{}[{}]", parent, i);
}

std::string describe(const YAML::Node& node) {
  if (!node.IsDefined() || node.IsNull()) return "an empty value";
  if (node.IsMap()) return "a map";
  if (node.IsSequence()) return fmt::format("a list of {}", node.size());
  return fmt::format("'{}'", node.Scalar());
}

// ---------------------------------------------------------------- Reader

Reader::Reader(std::string file, YAML::Node root) : file_(std::move(file)), root_(root) {}

MapReader Reader::root() { return MapReader(*this, root_, ""); }

void Reader::error(const YAML::Mark& mark, const std::string& key, const std::string& message) {
  Diagnostic d;
  d.file = file_;
  if (!mark.is_null()) {
    d.line = mark.line + 1;
    d.column = mark.column + 1;
  }
  d.key = key;
  d.message = message;
  diags_.push_back(std::move(d));
}

void Reader::error(const std::string& key, const std::string& message) {
  YAML::Mark mark = root_.Mark();
  YAML::Node cur = root_;
  for (const auto& seg : split_path(key)) {
    YAML::Mark where;
    YAML::Node next = child(cur, seg, &where);
    if (!next.IsDefined()) break;
    mark = where;
    cur.reset(next);
  }
  error(mark, key, message);
}

YAML::Node Reader::find(const std::string& key) const {
  YAML::Node cur = root_;
  for (const auto& seg : split_path(key)) {
    YAML::Node next = child(cur, seg);
    if (!next.IsDefined()) return next;
    cur.reset(next);
  }
  return cur;
}

bool Reader::clean(const std::string& path) const {
  return std::none_of(diags_.begin(), diags_.end(),
                      [&](const Diagnostic& d) { return starts_with_path(d.key, path); });
}

Reader::MapRecord& Reader::record(const std::string& path, const YAML::Node& node) {
  auto [it, inserted] = maps_.try_emplace(path);
  MapRecord& rec = it->second;
  if (!inserted || !node.IsMap()) return rec;
  for (auto kv = node.begin(); kv != node.end(); ++kv) {
    const YAML::Node& k = kv->first;
    if (!k.IsScalar()) {
      error(k.Mark(), path, fmt::format("keys must be plain names, got {}", describe(k)));
      continue;
    }
    const std::string name = k.Scalar();
    const auto dup = std::find_if(rec.entries.begin(), rec.entries.end(),
                                  [&](const Entry& e) { return e.name == name; });
    if (dup != rec.entries.end()) {
      error(k.Mark(), key_path(path, name),
            fmt::format("duplicate key '{}' (first given at line {})", name,
                        dup->key.Mark().line + 1));
      continue;
    }
    rec.entries.push_back(Entry{name, k, kv->second});
  }
  return rec;
}

void Reader::report_unknown_keys() {
  for (const auto& [path, rec] : maps_) {
    for (const auto& e : rec.entries) {
      if (std::find(rec.asked.begin(), rec.asked.end(), e.name) != rec.asked.end()) continue;
      const std::string where = path.empty() ? std::string("at the top level") : "in " + path;
      error(e.key.Mark(), key_path(path, e.name),
            fmt::format("unknown key '{}' {}{}", e.name, where,
                        suggest_and_list(e.name, rec.asked, "valid keys")));
    }
  }
}

// ---------------------------------------------------------------- MapReader

MapReader::MapReader(Reader& reader, const YAML::Node& node, std::string path,
                     const YAML::Mark& mark)
    : reader_(&reader), node_(node), path_(std::move(path)), mark_(mark) {
  if (mark_.is_null()) mark_ = node_.Mark();
  record_ = &reader.record(path_, node_);
}

YAML::Mark MapReader::mark_of(const std::string& key) {
  for (const auto& e : record_->entries)
    if (e.name == key) return e.value.IsNull() ? e.key.Mark() : e.value.Mark();
  return mark_;
}

bool MapReader::has(const std::string& key) { return get(key).IsDefined(); }

YAML::Node MapReader::get(const std::string& key) {
  if (std::find(record_->asked.begin(), record_->asked.end(), key) == record_->asked.end())
    record_->asked.push_back(key);
  for (const auto& e : record_->entries)
    if (e.name == key) return e.value;
  return YAML::Node(YAML::NodeType::Undefined);
}

void MapReader::error(const std::string& key, const std::string& message) {
  (void)get(key);
  reader_->error(mark_of(key), path(key), message);
}

void MapReader::missing(const std::string& key) {
  const std::string where = path_.empty() ? std::string() : " in " + path_;
  reader_->error(mark(), path(key), fmt::format("missing required key '{}'{}", key, where));
}

std::optional<double> MapReader::to_number(const YAML::Node& n, const std::string& p,
                                           const Bounds& b, const YAML::Mark& mark) {
  std::optional<double> v;
  if (n.IsScalar()) v = parse_double(n.Scalar());
  if (!v) {
    reader_->error(mark, p, fmt::format("expected a number, got {}", describe(n)));
    return std::nullopt;
  }
  if (!std::isfinite(*v)) {
    reader_->error(mark, p, fmt::format("expected a finite number, got {}", describe(n)));
    return std::nullopt;
  }
  if (const auto msg = b.violation(*v); !msg.empty()) {
    reader_->error(mark, p, msg);
    return std::nullopt;
  }
  return v;
}

bool MapReader::number(const std::string& key, double& out, const Bounds& b, bool required) {
  const YAML::Node n = get(key);
  if (!n.IsDefined()) {
    if (required) missing(key);
    return false;
  }
  const auto v = to_number(n, path(key), b, mark_of(key));
  if (v) out = *v;
  return v.has_value();
}

bool MapReader::integer(const std::string& key, long long& out, const Bounds& b,
                        bool required) {
  const YAML::Node n = get(key);
  if (!n.IsDefined()) {
    if (required) missing(key);
    return false;
  }
  std::optional<long long> v;
  if (n.IsScalar()) v = parse_integer(n.Scalar());
  if (!v) {
    reader_->error(mark_of(key), path(key), fmt::format("expected an integer, got {}", describe(n)));
    return false;
  }
  if (const auto msg = b.violation(static_cast<double>(*v)); !msg.empty()) {
    reader_->error(mark_of(key), path(key), msg);
    return false;
  }
  out = *v;
  return true;
}

bool MapReader::integer(const std::string& key, int& out, const Bounds& b, bool required) {
  Bounds bb = b;
  if (!bb.lo) bb.lo = static_cast<double>(std::numeric_limits<int>::min());
  if (!bb.hi) bb.hi = static_cast<double>(std::numeric_limits<int>::max());
  long long v = 0;
  if (!integer(key, v, bb, required)) return false;
  out = static_cast<int>(v);
  return true;
}

bool MapReader::text(const std::string& key, std::string& out, bool required) {
  const YAML::Node n = get(key);
  if (!n.IsDefined()) {
    if (required) missing(key);
    return false;
  }
  if (!n.IsScalar()) {
    reader_->error(mark_of(key), path(key), fmt::format("expected a string, got {}", describe(n)));
    return false;
  }
  out = n.Scalar();
  return true;
}

bool MapReader::choice(const std::string& key, std::string& out,
                       const std::vector<std::string>& choices, bool required,
                       const std::string& what) {
  std::string v;
  if (!text(key, v, required)) return false;
  if (std::find(choices.begin(), choices.end(), v) == choices.end()) {
    reader_->error(get(key).Mark(), path(key),
                   fmt::format("'{}' is not a valid {}{}", v, what.empty() ? key : what,
                               suggest_and_list(v, choices, "choices")));
    return false;
  }
  out = v;
  return true;
}

bool MapReader::flag(const std::string& key, bool& out, const std::string& what) {
  std::string v = out ? "true" : "false";
  if (!choice(key, v, {"true", "false"}, false, what.empty() ? key + " (true or false)" : what))
    return false;
  out = v == "true";
  return true;
}

bool MapReader::number_or(const std::string& key, std::optional<double>& out,
                          const std::string& keyword, const Bounds& b) {
  const YAML::Node n = get(key);
  if (!n.IsDefined()) return false;
  if (n.IsScalar() && trim(n.Scalar()) == keyword) {
    out.reset();
    return true;
  }
  if (n.IsScalar() && parse_double(n.Scalar())) {
    const auto v = to_number(n, path(key), b, mark_of(key));
    if (v) out = *v;
    return v.has_value();
  }
  const std::string hint = n.IsScalar() ? did_you_mean(n.Scalar(), {keyword}) : std::string();
  reader_->error(mark_of(key), path(key),
                 fmt::format("expected a number or '{}', got {}{}", keyword, describe(n), hint));
  return false;
}

std::optional<MapReader> MapReader::map(const std::string& key, bool required) {
  const YAML::Node n = get(key);
  if (!n.IsDefined()) {
    if (required) missing(key);
    return std::nullopt;
  }
  if (!n.IsMap() && !n.IsNull()) {
    reader_->error(mark_of(key), path(key), fmt::format("expected a map, got {}", describe(n)));
    return std::nullopt;
  }
  return MapReader(*reader_, n, path(key), mark_of(key));
}

std::vector<MapReader> MapReader::maps(const std::string& key, const std::string& what,
                                       bool required) {
  std::vector<MapReader> out;
  const YAML::Node n = get(key);
  if (!n.IsDefined()) {
    if (required) missing(key);
    return out;
  }
  if (n.IsNull()) return out;
  if (!n.IsSequence()) {
    reader_->error(mark_of(key), path(key),
                   fmt::format("expected a list of maps {}, got {}", what, describe(n)));
    return out;
  }
  for (std::size_t i = 0; i < n.size(); ++i) {
    const YAML::Node e = n[i];
    const std::string p = index_path(path(key), i);
    if (!e.IsMap()) {
      reader_->error(e.Mark(), p, fmt::format("expected a map {}, got {}", what, describe(e)));
      continue;
    }
    out.emplace_back(*reader_, e, p);
  }
  return out;
}

bool MapReader::pairs(const std::string& key, std::vector<std::array<double, 2>>& out,
                      bool required) {
  const YAML::Node n = get(key);
  if (!n.IsDefined()) {
    if (required) missing(key);
    return false;
  }
  if (!n.IsSequence()) {
    reader_->error(mark_of(key), path(key),
                   fmt::format("expected a list of [x, z] pairs, got {}", describe(n)));
    return false;
  }
  std::vector<std::array<double, 2>> v;
  bool ok = true;
  for (std::size_t i = 0; i < n.size(); ++i) {
    const YAML::Node e = n[i];
    const std::string p = index_path(path(key), i);
    if (!e.IsSequence() || e.size() != 2) {
      reader_->error(e.Mark(), p,
                     fmt::format("expected a list of [x, z] pairs; this element is {}",
                                 describe(e)));
      ok = false;
      continue;
    }
    const auto a = to_number(e[0], index_path(p, 0), {}, e[0].Mark());
    const auto b = to_number(e[1], index_path(p, 1), {}, e[1].Mark());
    if (!a || !b) {
      ok = false;
      continue;
    }
    v.push_back({*a, *b});
  }
  if (ok) out = std::move(v);
  return ok;
}

}  // namespace hywave::io
