#pragma once
// Binary archive of a model's state, for checkpoint and restart. One function per class,
// `void serialize(Archive&)`, serves both directions: while saving it reads the members
// into the archive, while loading it writes them back, in the same order. Named sections
// (`section("sph.solver")`) make a layout mismatch fail where it occurs, not later.
// Values are stored in the machine's byte order; a checkpoint is read back by the same
// build on the same kind of machine.
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace hywave {

// A checkpoint that cannot be read: truncated, corrupted, or from another layout.
class ArchiveError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class Archive {
 public:
  static Archive for_saving() { return Archive(false, {}); }
  static Archive for_loading(std::string bytes) { return Archive(true, std::move(bytes)); }

  bool loading() const { return loading_; }
  const std::string& bytes() const { return buf_; }
  bool at_end() const { return pos_ == buf_.size(); }

  template <class T>
    requires(std::is_arithmetic_v<T> || std::is_enum_v<T>)
  void operator()(T& v) {
    raw(&v, sizeof(T));
  }
  void operator()(std::string& s) {
    std::uint64_t n = s.size();
    (*this)(n);
    if (loading_) {
      need(n);
      s.assign(buf_.data() + pos_, n);
      pos_ += n;
    } else {
      buf_.append(s);
    }
  }
  template <class T>
  void operator()(std::vector<T>& v) {
    std::uint64_t n = v.size();
    (*this)(n);
    if constexpr (std::is_arithmetic_v<T> || std::is_enum_v<T>) {
      if (loading_) {
        need(n * sizeof(T));
        v.resize(n);
      }
      if (n > 0) raw(v.data(), n * sizeof(T));
    } else {
      if (loading_) {
        count(n);
        v.resize(n);
      }
      for (auto& e : v) (*this)(e);
    }
  }
  template <class A, class B>
  void operator()(std::pair<A, B>& p) {
    (*this)(p.first);
    (*this)(p.second);
  }
  // any class with a serialize(Archive&) member
  template <class T>
    requires(!std::is_arithmetic_v<T> && !std::is_enum_v<T>)
  void operator()(T& t) {
    t.serialize(*this);
  }
  // Loading: a stored count of elements of at least one byte each must fit in what is left
  // (a damaged count must not allocate without bound).
  void count(std::uint64_t n) const {
    if (loading_) need(n);
  }
  // A named mark: saving writes it, loading requires the same name here.
  void section(const char* name) {
    std::string s = name;
    if (!loading_) return (*this)(s);
    std::string got;
    (*this)(got);
    if (got != s)
      throw ArchiveError("checkpoint layout: expected section '" + s + "', found '" +
                         got.substr(0, 64) + "'");
  }
  // Loading: the stored count must equal what the model has (a particle count, a node count).
  template <class T>
  void expect(T value, const char* what) {
    T v = value;
    (*this)(v);
    if (loading_ && v != value)
      throw ArchiveError(std::string("checkpoint layout: ") + what + " differs (stored " +
                         std::to_string(v) + ", the case gives " + std::to_string(value) + ")");
  }

 private:
  Archive(bool loading, std::string bytes) : loading_(loading), buf_(std::move(bytes)) {}
  void need(std::uint64_t n) const {
    if (n > buf_.size() - pos_) throw ArchiveError("checkpoint ends early (truncated?)");
  }
  void raw(void* p, std::size_t n) {
    if (loading_) {
      need(n);
      std::memcpy(p, buf_.data() + pos_, n);
      pos_ += n;
    } else {
      buf_.append(static_cast<const char*>(p), n);
    }
  }
  bool loading_;
  std::string buf_;
  std::size_t pos_ = 0;
};

// FNV-1a, 64 bit: the checkpoint's checksum and the case's physics hash.
inline std::uint64_t fnv1a64(const char* p, std::size_t n, std::uint64_t h = 14695981039346656037ull) {
  for (std::size_t i = 0; i < n; ++i) {
    h ^= static_cast<unsigned char>(p[i]);
    h *= 1099511628211ull;
  }
  return h;
}
inline std::uint64_t fnv1a64(const std::string& s) { return fnv1a64(s.data(), s.size()); }

}  // namespace hywave
