#include "sph/particles.hpp"

#include <algorithm>
#include <stdexcept>
#include <type_traits>

namespace hywave::sph {

namespace {

// Applies f to every per-particle array (one place to list them: add a field here too).
template <class P, class F>
void for_each_field(P& s, F&& f) {
  f(s.x);
  f(s.z);
  f(s.u);
  f(s.w);
  f(s.rho);
  f(s.p);
  f(s.m);
  f(s.kind);
  f(s.free_surface);
  f(s.id);
}

}  // namespace

std::size_t Particles::add(double x_, double z_, double u_, double w_, double rho_, double m_,
                           Kind k) {
  return append(x_, z_, u_, w_, rho_, 0.0, m_, k, 0, next_id++);
}

std::size_t Particles::append(double x_, double z_, double u_, double w_, double rho_, double p_,
                              double m_, Kind k, std::uint8_t fs, std::int64_t id_) {
  x.push_back(x_);
  z.push_back(z_);
  u.push_back(u_);
  w.push_back(w_);
  rho.push_back(rho_);
  p.push_back(p_);
  m.push_back(m_);
  kind.push_back(k);
  free_surface.push_back(fs);
  id.push_back(id_);
  ++layout;
  return x.size() - 1;
}

void Particles::remove(std::vector<std::size_t> indices) { remove_in_place(indices); }

void Particles::remove_in_place(std::vector<std::size_t>& indices) {
  if (indices.empty()) return;
  const std::size_t n = size();
  std::sort(indices.begin(), indices.end());
  if (std::adjacent_find(indices.begin(), indices.end()) != indices.end())
    throw std::invalid_argument("Particles::remove: duplicate index");
  if (indices.back() >= n) throw std::out_of_range("Particles::remove: index out of range");
  // Stable compaction: survivors keep their relative order.
  ++layout;
  for_each_field(*this, [&](auto& a) {
    std::size_t k = 0, next = 0;
    for (std::size_t i = 0; i < n; ++i) {
      if (next < indices.size() && indices[next] == i) {
        ++next;
        continue;
      }
      a[k++] = a[i];
    }
    a.resize(k);
  });
}

void Particles::permute(const std::vector<std::size_t>& perm) {
  PermuteBuffers buffers;
  permute(perm, buffers);
}

void Particles::permute(const std::vector<std::size_t>& perm, PermuteBuffers& buffers) {
  if (perm.size() != size()) throw std::invalid_argument("Particles::permute: size mismatch");
  ++layout;
  for_each_field(*this, [&](auto& a) {
    using V = std::remove_reference_t<decltype(a)>;
    V& b = [&]() -> V& {
      if constexpr (std::is_same_v<V, std::vector<double>>) return buffers.real;
      else if constexpr (std::is_same_v<V, std::vector<Kind>>) return buffers.kind;
      else if constexpr (std::is_same_v<V, std::vector<std::uint8_t>>) return buffers.flag;
      else return buffers.id;
    }();
    b.resize(a.size());
    for (std::size_t k = 0; k < perm.size(); ++k) b[k] = a[perm[k]];
    a.swap(b);
  });
}

void Particles::reserve(std::size_t n) {
  for_each_field(*this, [&](auto& a) { a.reserve(n); });
}

}  // namespace hywave::sph
