#pragma once
// Byte packing of the per-pair and per-bond state that ranks hand back at the end of a
// parallel dynamics window (ContactModel::pack_window / unpack_window). Plain copies of
// trivially copyable values; a Reader throws std::logic_error when a buffer is short.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <type_traits>
#include <vector>

namespace floes::window_pack {

/// dst[k] = src[idx[k]] for every k, copied run by run: a window's element, pair and bond
/// subsets are long runs of consecutive indices (the owned block), so this is mostly memcpy.
template <class T>
void gather(const std::vector<T>& src, const std::vector<std::uint32_t>& idx, std::vector<T>& dst) {
  static_assert(std::is_trivially_copyable_v<T>);
  const std::size_t n = idx.size();
  dst.resize(n);
  const T* s = src.data();
  T* d = dst.data();
  const std::uint32_t* p = idx.data();
  for (std::size_t k = 0; k < n;) {
    std::size_t e = k + 1;
    while (e < n && p[e] == p[e - 1] + 1) ++e;
    std::memcpy(d + k, s + p[k], (e - k) * sizeof(T));
    k = e;
  }
}

template <class T>
void put(std::vector<char>& out, const T& v) {
  static_assert(std::is_trivially_copyable_v<T>);
  const std::size_t at = out.size();
  out.resize(at + sizeof(T));
  std::memcpy(out.data() + at, &v, sizeof(T));
}

template <class T>
void put_vector(std::vector<char>& out, const std::vector<T>& v) {
  static_assert(std::is_trivially_copyable_v<T>);
  put<std::size_t>(out, v.size());
  const std::size_t at = out.size();
  out.resize(at + v.size() * sizeof(T));
  if (!v.empty()) std::memcpy(out.data() + at, v.data(), v.size() * sizeof(T));
}

class Reader {
 public:
  explicit Reader(const std::vector<char>& b) : b_(b) {}
  template <class T>
  T get() {
    static_assert(std::is_trivially_copyable_v<T>);
    need(sizeof(T));
    T v;
    std::memcpy(&v, b_.data() + at_, sizeof(T));
    at_ += sizeof(T);
    return v;
  }
  template <class T>
  std::vector<T> get_vector() {
    const std::size_t n = get<std::size_t>();
    need(n * sizeof(T));
    std::vector<T> v(n);
    if (n) std::memcpy(v.data(), b_.data() + at_, n * sizeof(T));
    at_ += n * sizeof(T);
    return v;
  }
  bool done() const { return at_ == b_.size(); }

 private:
  void need(std::size_t n) const {
    if (at_ + n > b_.size()) throw std::logic_error("window_pack: buffer too short");
  }
  const std::vector<char>& b_;
  std::size_t at_ = 0;
};

}  // namespace floes::window_pack
