#pragma once
// Comm: the communicator of a parallel run (ARCHITECTURE "Parallelism"). One API, two
// backends: MPI (MPI_COMM_WORLD, when floes is built with MPI and started under mpirun) and a
// serial one (rank 0 of 1) that every collective reduces to a copy. Nothing here includes
// mpi.h, so callers compile the same in both builds.
//
// Collectives over doubles that add (sums) are deliberately absent: a floating-point sum that
// depends on how values are spread over ranks would make answers depend on the rank count.
// Use exact_sum.hpp (reproducible_sum) instead. max/min/any and integer sums are exact.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <initializer_list>
#include <memory>
#include <string>
#include <type_traits>
#include <vector>

#include "core/aligned_vector.hpp"

namespace floes {

/// Initialises MPI for the life of the process part that runs floes (main): MPI_Init_thread
/// in the constructor, MPI_Finalize in the destructor. A no-op in the serial build, when MPI
/// was already initialised by a host (a coupler that owns MPI), and when no MPI launcher
/// started the process (no OMPI_COMM_WORLD_SIZE, PMIX_RANK, PMI_RANK, PMI_SIZE,
/// MPI_LOCALNRANKS or MV2_COMM_WORLD_RANK in the environment; FLOES_MPI_INIT=1 forces it):
/// a serial run then costs no MPI start-up.
class MpiSession {
 public:
  MpiSession(int* argc, char*** argv);
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
  /// Stop every rank with exit code `code` (MPI_Abort; std::exit in the serial build).
  [[noreturn]] static void abort(int code);
  /// True when floes was built with MPI.
  static bool built_with_mpi();

 private:
  bool owns_ = false;
};

class Comm {
 public:
  /// Serial communicator: rank 0 of 1.
  Comm();
  /// MPI_COMM_WORLD when MPI is initialised, otherwise the serial communicator.
  static Comm world();

  int rank() const { return rank_; }
  int size() const { return size_; }
  bool root() const { return rank_ == 0; }
  bool parallel() const { return size_ > 1; }

  void barrier() const;
  double max(double v) const;
  /// Element-wise max in place.
  void max(double* v, std::size_t n) const;
  double min(double v) const;
  bool any(bool v) const;
  std::int64_t sum(std::int64_t v) const;
  /// Element-wise integer sum in place (exact, any order).
  void sum(std::int64_t* v, std::size_t n) const;

  /// Concatenation of every rank's `local`, in rank order; counts[r] = rank r's length.
  template <class T>
  std::vector<T> allgatherv(const std::vector<T>& local,
                            std::vector<std::size_t>* counts = nullptr) const {
    static_assert(std::is_trivially_copyable_v<T>);
    std::vector<char> bytes;
    std::vector<std::size_t> nb;
    allgatherv_bytes(local.data(), local.size() * sizeof(T), bytes, nb);
    std::vector<T> out(bytes.size() / sizeof(T));
    if (!bytes.empty()) std::memcpy(out.data(), bytes.data(), bytes.size());
    if (counts) {
      counts->resize(nb.size());
      for (std::size_t r = 0; r < nb.size(); ++r) (*counts)[r] = nb[r] / sizeof(T);
    }
    return out;
  }

  /// In place: rank r holds v[offsets[r], offsets[r + 1]) (offsets has size() + 1 entries,
  /// the same on every rank); afterwards every rank holds every block.
  void allgather_blocks(double* v, const std::vector<std::size_t>& offsets) const;
  /// The same for several arrays of the same length in one message (packed).
  void allgather_blocks(const std::vector<double*>& arrays,
                        const std::vector<std::size_t>& offsets) const;
  void allgather_blocks(std::initializer_list<double*> arrays,
                        const std::vector<std::size_t>& offsets) const {
    allgather_blocks(std::vector<double*>(arrays), offsets);
  }

  /// send[r] goes to rank r; returns recv[r], what rank r sent here.
  template <class T>
  std::vector<std::vector<T>> alltoallv(const std::vector<std::vector<T>>& send) const {
    static_assert(std::is_trivially_copyable_v<T>);
    std::vector<std::vector<char>> sb(send.size()), rb;
    for (std::size_t r = 0; r < send.size(); ++r) {
      sb[r].resize(send[r].size() * sizeof(T));
      if (!sb[r].empty()) std::memcpy(sb[r].data(), send[r].data(), sb[r].size());
    }
    alltoallv_bytes(sb, rb);
    std::vector<std::vector<T>> out(rb.size());
    for (std::size_t r = 0; r < rb.size(); ++r) {
      out[r].resize(rb[r].size() / sizeof(T));
      if (!rb[r].empty()) std::memcpy(out[r].data(), rb[r].data(), rb[r].size());
    }
    return out;
  }

  /// Point-to-point exchange of doubles whose counts both sides know (a halo exchange with a
  /// plan): send[r] goes to rank r, recv[r] (already sized) is filled with what rank r sent
  /// here. Ranks with empty buffers in both directions exchange no message. Serial: nothing
  /// (a rank does not send to itself; send[0] and recv[0] must be empty).
  void exchange(const std::vector<std::vector<double>>& send,
                std::vector<std::vector<double>>& recv) const;
  /// The same exchange in parts, so that work can run while the messages travel:
  /// exchange_begin posts it, and exchange_wait_recv returns once every recv[r] is filled
  /// (`recv` stays untouched until then). The sends may stay pending over one more exchange:
  /// exchange_begin first completes those of the exchange before the last one, and
  /// exchange_wait_send_older those of every exchange but the last; exchange_wait_send
  /// completes all. Until its sends complete, an exchange's `send` must stay as it is (a halo
  /// alternates two sets of send buffers). A send completes once the neighbour has received
  /// it; not waiting for that at once, and not until an exchange later, is what spares a rank
  /// from waiting for a neighbour that runs a little behind.
  void exchange_begin(const std::vector<std::vector<double>>& send,
                      std::vector<std::vector<double>>& recv) const;
  void exchange_wait_recv() const;
  void exchange_wait_send() const;
  void exchange_wait_send_older() const;

  /// Every rank's bytes, concatenated in rank order into the front of buf (which grows when
  /// it must and never shrinks: a buffer kept between calls is not faulted in again), with
  /// counts[r] = rank r's bytes.
  ///
  /// Large gathers kept between calls (a window's close, a shared pair search) receive into
  /// an AlignedVector, whose blocks of 4 MiB and more lie on huge pages. Open MPI's
  /// single-copy transfer (CMA) is slow the first time it writes into 4 KiB pages, even ones
  /// already written by their owner: 0.055 s for a first gather of 30 MB from each of 2 ranks
  /// into such a buffer, 0.007-0.01 s for later ones and for a first one into huge pages
  /// (docs/results/mpi.md, "Receive buffers on huge pages").
  void allgatherv_into(const void* data, std::size_t bytes, std::vector<char>& buf,
                       std::vector<std::size_t>& counts) const;
  void allgatherv_into(const void* data, std::size_t bytes, AlignedVector<char>& buf,
                       std::vector<std::size_t>& counts) const;

  /// Root's v (length and values) on every rank.
  template <class T>
  void broadcast(std::vector<T>& v, int from = 0) const {
    static_assert(std::is_trivially_copyable_v<T>);
    std::vector<char> b(v.size() * sizeof(T));
    if (!b.empty()) std::memcpy(b.data(), v.data(), b.size());
    broadcast_bytes(b, from);
    v.resize(b.size() / sizeof(T));
    if (!b.empty()) std::memcpy(v.data(), b.data(), b.size());
  }
  void broadcast(std::string& s, int from = 0) const;

 private:
  struct Impl;
  template <class Buffer>
  void gather_into(const void* data, std::size_t bytes, Buffer& buf,
                   std::vector<std::size_t>& counts) const;
  void allgatherv_bytes(const void* data, std::size_t bytes, std::vector<char>& out,
                        std::vector<std::size_t>& counts) const;
  void alltoallv_bytes(const std::vector<std::vector<char>>& send,
                       std::vector<std::vector<char>>& recv) const;
  void broadcast_bytes(std::vector<char>& b, int from) const;

  std::shared_ptr<const Impl> impl_;  // null: serial
  int rank_ = 0, size_ = 1;
};

}  // namespace floes
