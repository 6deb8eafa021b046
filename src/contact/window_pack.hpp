#pragma once
// Byte packing of the per-pair and per-bond state that ranks hand back at the end of a
// parallel dynamics window (ContactModel::pack_window / unpack_window). Plain copies of
// trivially copyable values; a Reader throws std::logic_error when a buffer is short.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <span>
#include <stdexcept>
#include <type_traits>
#include <vector>

namespace floes::window_pack {

/// Room for n values in v, with 1/4 to spare when it must grow: the windows' arrays are
/// refilled at every opening, and the blocks move by a few elements each time; growing to the
/// exact size reallocated them at every opening that grew a block (fresh pages: a replanning
/// opening took 0.3 s instead of 0.07 s at 1M elements on 2 ranks). With 1/16 a rebalance
/// that moved 10-20 % of a block to the faster rank still reallocated every array of that
/// rank's window, and the copies into fresh pages doubled what its reopening cost (P1 1M,
/// 0.27-0.29 s against 0.18-0.19 s with 1/4; docs/results/mpi.md). The room is written
/// (zeros) when it is made, so its pages are faulted in then, at the set-up's opening, and
/// not by the rebalance that grows into it: that fault-in was still half of the growing
/// rank's reopening (docs/results/mpi.md, "Room faulted in when it is made").
/// reserve_at_least: room for `capacity` values, made the same way (none when v has it).
template <class T, class A>
void reserve_at_least(std::vector<T, A>& v, std::size_t capacity) {
  static_assert(std::is_trivially_copyable_v<T>);
  if (capacity <= v.capacity()) return;
  v.reserve(capacity);
  const std::size_t size = v.size();
  v.resize(v.capacity());  // value-initialised: every page of the room written once
  v.resize(size);
}
template <class T, class A>
void reserve_growing(std::vector<T, A>& v, std::size_t n) {
  if (n > v.capacity()) reserve_at_least(v, n + n / 4);
}
/// v.resize(n) through reserve_growing.
template <class T, class A>
void resize_growing(std::vector<T, A>& v, std::size_t n) {
  reserve_growing(v, n);
  v.resize(n);
}

/// dst[k] = src[idx[k]] for every k, copied run by run: a window's element, pair and bond
/// subsets are long runs of consecutive indices (the owned block), so this is mostly memcpy.
template <class T, class A, class B>
void gather(const std::vector<T, A>& src, const std::vector<std::uint32_t>& idx,
            std::vector<T, B>& dst) {
  static_assert(std::is_trivially_copyable_v<T>);
  const std::size_t n = idx.size();
  resize_growing(dst, n);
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

/// Give dst (empty) the storage of a vector that is no longer needed: its contents are
/// dropped, its capacity is kept. A window refills the arrays of the last one in pages already
/// faulted in (faulting in the ~40 MB of springs of a 1M-element window on 2 ranks took
/// ~0.06 s on the benchmark VM, as long as two of its sub-steps).
template <class T, class A>
void recycle(std::vector<T, A>& dst, std::vector<T, A>& spare) {
  dst.swap(spare);
  dst.clear();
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

/// put_vector of several arrays at once, of their entries k < n with keep(k): the vector of
/// get_0(k), then that of get_1(k), ... Written in place (counted first), so a pack of ~1M
/// entries needs no scratch arrays.
template <class Keep, class... Get>
void put_selected(std::vector<char>& out, std::size_t n, Keep keep, Get... get) {
  constexpr std::size_t nv = sizeof...(Get);
  static_assert((std::is_trivially_copyable_v<decltype(get(std::size_t{}))> && ...));
  const std::size_t size[nv] = {sizeof(decltype(get(std::size_t{})))...};
  std::size_t m = 0;
  for (std::size_t k = 0; k < n; ++k) m += keep(k) ? 1 : 0;
  std::size_t total = 0;
  for (const std::size_t s : size) total += sizeof(std::size_t) + m * s;
  const std::size_t at = out.size();
  out.resize(at + total);
  char* p[nv];
  char* q = out.data() + at;
  for (std::size_t v = 0; v < nv; ++v) {
    std::memcpy(q, &m, sizeof m);
    p[v] = q + sizeof m;
    q = p[v] + m * size[v];
  }
  for (std::size_t k = 0; k < n; ++k) {
    if (!keep(k)) continue;
    std::size_t v = 0;
    auto write = [&](const auto& x) {
      std::memcpy(p[v], &x, sizeof x);
      p[v++] += sizeof x;
    };
    (write(get(k)), ...);
  }
}

/// An array inside a packed buffer, read in place (entries may sit at any byte offset).
template <class T>
class PackedArray {
 public:
  PackedArray(const char* p, std::size_t n) : p_(p), n_(n) {}
  std::size_t size() const { return n_; }
  T operator[](std::size_t k) const {
    T v;
    std::memcpy(&v, p_ + k * sizeof(T), sizeof(T));
    return v;
  }

 private:
  const char* p_;
  std::size_t n_;
};

class Reader {
 public:
  explicit Reader(std::span<const char> b) : b_(b) {}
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
  /// What put_vector wrote, appended to `dst` (one copy).
  template <class T>
  void append_vector(std::vector<T>& dst) {
    static_assert(std::is_trivially_copyable_v<T>);
    const std::size_t n = get<std::size_t>();
    need(n * sizeof(T));
    const std::size_t at = dst.size();
    dst.resize(at + n);
    if (n) std::memcpy(dst.data() + at, b_.data() + at_, n * sizeof(T));
    at_ += n * sizeof(T);
  }
  /// What put_vector wrote, without a copy: valid while the buffer is.
  template <class T>
  PackedArray<T> get_array() {
    static_assert(std::is_trivially_copyable_v<T>);
    const std::size_t n = get<std::size_t>();
    need(n * sizeof(T));
    const PackedArray<T> a(b_.data() + at_, n);
    at_ += n * sizeof(T);
    return a;
  }
  bool done() const { return at_ == b_.size(); }

 private:
  void need(std::size_t n) const {
    if (at_ + n > b_.size()) throw std::logic_error("window_pack: buffer too short");
  }
  std::span<const char> b_;
  std::size_t at_ = 0;
};

}  // namespace floes::window_pack
