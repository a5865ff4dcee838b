#include "io/case_overrides.hpp"

#include <fmt/format.h>

#include <charconv>

#include "io/yaml_reader.hpp"

namespace hywave::io {

namespace {

std::vector<std::string> split_dots(const std::string& s) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : s) {
    if (c == '.') {
      out.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  out.push_back(cur);
  return out;
}

bool parse_index(const std::string& s, std::size_t& out) {
  if (s.empty()) return false;
  const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc() && p == s.data() + s.size();
}

bool map_has(const YAML::Node& n, const std::string& key) {
  for (auto it = n.begin(); it != n.end(); ++it)
    if (it->first.IsScalar() && it->first.Scalar() == key) return true;
  return false;
}

Diagnostic set_error(const Override& o, const std::string& message) {
  return Diagnostic{"--set", 0, 0, o.path, message};
}

// Applies one override; returns the path to attribute, or "" on failure (reported).
std::string apply_one(YAML::Node& root, const Override& o, std::vector<Diagnostic>& diags) {
  if (o.path.empty()) {
    diags.push_back(set_error(o, "empty key path; write --set key.path=value"));
    return {};
  }
  const auto segs = split_dots(o.path);
  for (const auto& s : segs) {
    if (s.empty()) {
      diags.push_back(set_error(o, "empty segment in the key path (two dots, or a leading or "
                                   "trailing dot)"));
      return {};
    }
  }
  YAML::Node value;
  try {
    value = YAML::Load(o.value);
  } catch (const YAML::Exception& e) {
    diags.push_back(set_error(o, fmt::format("cannot read the value '{}' as YAML: {}", o.value, e.msg)));
    return {};
  }

  YAML::Node cur;
  cur.reset(root);
  std::string path;     // reader form of the part followed so far
  std::string created;  // first node this override creates
  for (std::size_t i = 0; i < segs.size(); ++i) {
    const std::string& seg = segs[i];
    const bool last = i + 1 == segs.size();
    if (cur.IsSequence()) {
      std::size_t idx = 0;
      if (!parse_index(seg, idx)) {
        diags.push_back(set_error(o, fmt::format("'{}' is not a list index: {} is a list of {}",
                                                 seg, path, cur.size())));
        return {};
      }
      if (idx >= cur.size()) {
        diags.push_back(set_error(
            o, fmt::format("index {} is past the end of {} ({} element{})", idx, path,
                           cur.size(), cur.size() == 1 ? "" : "s")));
        return {};
      }
      path = index_path(path, idx);
      if (last) {
        cur[idx] = value;
      } else {
        YAML::Node next = cur[idx];
        cur.reset(next);
      }
      continue;
    }
    if (!cur.IsMap() && !cur.IsNull()) {
      diags.push_back(set_error(
          o, fmt::format("cannot follow '{}': {} is {}, not a map or a list", seg,
                         path.empty() ? std::string("the top level") : path, describe(cur))));
      return {};
    }
    const bool exists = cur.IsMap() && map_has(cur, seg);
    path = key_path(path, seg);
    if (!exists && created.empty()) created = path;
    if (last) {
      cur[seg] = value;
    } else {
      if (!exists) cur[seg] = YAML::Node(YAML::NodeType::Map);
      YAML::Node next = cur[seg];
      cur.reset(next);
    }
  }
  return created.empty() ? path : created;
}

bool at_or_below(const std::string& key, const std::string& path) {
  if (key.size() < path.size() || key.compare(0, path.size(), path) != 0) return false;
  return key.size() == path.size() || key[path.size()] == '.' || key[path.size()] == '[';
}

}  // namespace

std::vector<std::string> apply_overrides(YAML::Node& root, const std::vector<Override>& overrides,
                                         std::vector<Diagnostic>& diags) {
  std::vector<std::string> paths;
  for (const auto& o : overrides) {
    const std::string p = apply_one(root, o, diags);
    if (!p.empty()) paths.push_back(p);
  }
  return paths;
}

void attribute_to_overrides(std::vector<Diagnostic>& diags, const std::vector<std::string>& paths) {
  for (auto& d : diags) {
    if (d.file == "--set") continue;
    for (const auto& p : paths) {
      if (!d.key.empty() && at_or_below(d.key, p)) {
        d.file = "--set";
        d.line = 0;
        d.column = 0;
        break;
      }
    }
  }
}

}  // namespace hywave::io
