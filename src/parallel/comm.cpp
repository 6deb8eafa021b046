#include "parallel/comm.hpp"

#include <algorithm>
#include <climits>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <string>

#include "core/error.hpp"

#ifdef FLOES_HAVE_MPI
#include <mpi.h>
#endif

namespace floes {

namespace {
int checked_int(std::size_t n, const char* what) {
  if (n > static_cast<std::size_t>(INT_MAX)) {
    throw Error(std::string("parallel: ") + what + " of " + std::to_string(n) +
                " bytes exceeds one MPI message (2^31 - 1 bytes); use more ranks");
  }
  return static_cast<int>(n);
}

// allgatherv_into on one process: its own bytes.
template <class Buffer>
void gather_own_bytes(const void* data, std::size_t bytes, Buffer& buf,
                      std::vector<std::size_t>& counts) {
  if (buf.size() < bytes) buf.resize(bytes);
  if (bytes) std::memcpy(buf.data(), data, bytes);
  counts.assign(1, bytes);
}
}  // namespace

#ifdef FLOES_HAVE_MPI

struct Comm::Impl {
  MPI_Comm comm = MPI_COMM_WORLD;
  mutable std::vector<MPI_Request> recv_pending;  // of exchange_begin
  // the sends of the last two exchange_begin calls, the older first
  mutable std::vector<MPI_Request> send_pending[2];
  mutable int send_gens = 0;
};

namespace {
void check(int rc, const char* call) {
  if (rc != MPI_SUCCESS) throw Error(std::string("parallel: ") + call + " failed");
}
}  // namespace

namespace {
// True when a process manager started this process (mpirun, mpiexec, srun): only then is MPI
// initialised, since a singleton MPI_Init costs most of a second per serial `floes` call.
bool launched_by_mpi() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE",
                        "MPI_LOCALNRANKS", "MV2_COMM_WORLD_RANK", "FLOES_MPI_INIT"}) {
    if (std::getenv(v)) return true;
  }
  return false;
}
}  // namespace

MpiSession::MpiSession(int* argc, char*** argv) {
  int init = 0;
  MPI_Initialized(&init);
  if (!init && launched_by_mpi()) {
    int provided = 0;
    check(MPI_Init_thread(argc, argv, MPI_THREAD_FUNNELED, &provided), "MPI_Init_thread");
    owns_ = true;
  }
}

MpiSession::~MpiSession() {
  int fin = 0;
  MPI_Finalized(&fin);
  if (owns_ && !fin) MPI_Finalize();
}

void MpiSession::abort(int code) {
  int init = 0, fin = 0;
  MPI_Initialized(&init);
  MPI_Finalized(&fin);
  int size = 1;
  if (init && !fin) MPI_Comm_size(MPI_COMM_WORLD, &size);
  if (size > 1) MPI_Abort(MPI_COMM_WORLD, code);
  std::exit(code);
}

bool MpiSession::built_with_mpi() {
  return true;
}

Comm::Comm() = default;

Comm Comm::world() {
  Comm c;
  int init = 0, fin = 0;
  MPI_Initialized(&init);
  MPI_Finalized(&fin);
  if (!init || fin) return c;
  auto impl = std::make_shared<Impl>();
  MPI_Comm_rank(impl->comm, &c.rank_);
  MPI_Comm_size(impl->comm, &c.size_);
  if (c.size_ > 1) c.impl_ = impl;
  return c;
}

void Comm::barrier() const {
  if (impl_) check(MPI_Barrier(impl_->comm), "MPI_Barrier");
}

double Comm::max(double v) const {
  if (!impl_) return v;
  double out = v;
  check(MPI_Allreduce(&v, &out, 1, MPI_DOUBLE, MPI_MAX, impl_->comm), "MPI_Allreduce(max)");
  return out;
}

void Comm::max(double* v, std::size_t n) const {
  if (!impl_ || n == 0) return;
  check(MPI_Allreduce(MPI_IN_PLACE, v, checked_int(n, "max"), MPI_DOUBLE, MPI_MAX, impl_->comm),
        "MPI_Allreduce(max)");
}

double Comm::min(double v) const {
  if (!impl_) return v;
  double out = v;
  check(MPI_Allreduce(&v, &out, 1, MPI_DOUBLE, MPI_MIN, impl_->comm), "MPI_Allreduce(min)");
  return out;
}

bool Comm::any(bool v) const {
  if (!impl_) return v;
  int in = v ? 1 : 0, out = 0;
  check(MPI_Allreduce(&in, &out, 1, MPI_INT, MPI_LOR, impl_->comm), "MPI_Allreduce(lor)");
  return out != 0;
}

std::int64_t Comm::sum(std::int64_t v) const {
  sum(&v, 1);
  return v;
}

void Comm::sum(std::int64_t* v, std::size_t n) const {
  if (!impl_ || n == 0) return;
  check(MPI_Allreduce(MPI_IN_PLACE, v, checked_int(n, "integer sum"), MPI_INT64_T, MPI_SUM,
                      impl_->comm),
        "MPI_Allreduce(sum)");
}

void Comm::allgather_blocks(double* v, const std::vector<std::size_t>& offsets) const {
  if (!impl_) return;
  if (offsets.size() != static_cast<std::size_t>(size_) + 1) {
    throw Error("parallel: allgather_blocks needs size() + 1 offsets");
  }
  std::vector<int> counts(size_), displs(size_);
  for (int r = 0; r < size_; ++r) {
    counts[r] = checked_int(offsets[r + 1] - offsets[r], "block");
    displs[r] = checked_int(offsets[r], "block offset");
  }
  check(MPI_Allgatherv(MPI_IN_PLACE, 0, MPI_DATATYPE_NULL, v, counts.data(), displs.data(),
                       MPI_DOUBLE, impl_->comm),
        "MPI_Allgatherv(blocks)");
}

void Comm::allgather_blocks(const std::vector<double*>& arrays,
                            const std::vector<std::size_t>& offsets) const {
  if (!impl_ || arrays.empty()) return;
  if (offsets.size() != static_cast<std::size_t>(size_) + 1) {
    throw Error("parallel: allgather_blocks needs size() + 1 offsets");
  }
  // Large blocks: each array in place (no packing buffer to allocate, fill and read back).
  // Decided on the total, the same on every rank (the blocks' sizes differ between ranks and
  // every rank must make the same collective calls).
  constexpr std::size_t kInPlace = 1u << 16;  // elements per block, on average
  if (offsets[size_] >= kInPlace * static_cast<std::size_t>(size_)) {
    for (double* v : arrays) allgather_blocks(v, offsets);
    return;
  }
  // Small blocks: packed as [rank 0: array 0 block, array 1 block, ...][rank 1: ...], one
  // Allgatherv (message latency rules).
  const std::size_t na = arrays.size();
  std::vector<int> counts(size_), displs(size_);
  for (int r = 0; r < size_; ++r) {
    counts[r] = checked_int(na * (offsets[r + 1] - offsets[r]), "block");
    displs[r] = checked_int(na * offsets[r], "block offset");
  }
  std::vector<double> buf(na * offsets[size_]);
  const std::size_t lo = offsets[rank_], len = offsets[rank_ + 1] - lo;
  {
    std::size_t a = 0;
    for (double* v : arrays)
      std::memcpy(buf.data() + na * lo + a++ * len, v + lo, len * sizeof(double));
  }
  check(MPI_Allgatherv(MPI_IN_PLACE, 0, MPI_DATATYPE_NULL, buf.data(), counts.data(), displs.data(),
                       MPI_DOUBLE, impl_->comm),
        "MPI_Allgatherv(blocks)");
  for (int r = 0; r < size_; ++r) {
    if (r == rank_) continue;
    const std::size_t rlo = offsets[r], rlen = offsets[r + 1] - rlo;
    std::size_t a = 0;
    for (double* v : arrays) {
      std::memcpy(v + rlo, buf.data() + na * rlo + a++ * rlen, rlen * sizeof(double));
    }
  }
}

template <class Buffer>
void Comm::gather_into(const void* data, std::size_t bytes, Buffer& buf,
                       std::vector<std::size_t>& counts) const {
  if (!impl_) return gather_own_bytes(data, bytes, buf, counts);
  const int nb = checked_int(bytes, "gather");
  std::vector<int> all(size_), displs(size_);
  check(MPI_Allgather(&nb, 1, MPI_INT, all.data(), 1, MPI_INT, impl_->comm), "MPI_Allgather");
  std::size_t total = 0;
  counts.resize(size_);
  for (int r = 0; r < size_; ++r) {
    displs[r] = checked_int(total, "gather");
    counts[r] = static_cast<std::size_t>(all[r]);
    total += counts[r];
  }
  checked_int(total, "gather");
  if (buf.size() < total) buf.resize(total);
  check(MPI_Allgatherv(data, nb, MPI_BYTE, buf.data(), all.data(), displs.data(), MPI_BYTE,
                       impl_->comm),
        "MPI_Allgatherv");
}

void Comm::exchange(const std::vector<std::vector<double>>& send,
                    std::vector<std::vector<double>>& recv) const {
  exchange_begin(send, recv);
  exchange_wait_recv();
  exchange_wait_send();
}

void Comm::exchange_begin(const std::vector<std::vector<double>>& send,
                          std::vector<std::vector<double>>& recv) const {
  if (send.size() != static_cast<std::size_t>(size_) || recv.size() != send.size())
    throw Error("parallel: exchange needs one send and one receive buffer per rank");
  if (!impl_) return;
  if (impl_->send_gens == 2) exchange_wait_send_older();
  if (!impl_->recv_pending.empty())
    throw std::logic_error("parallel: exchange_begin before the last exchange's receives");
  for (int r = 0; r < size_; ++r) {
    if (r == rank_ || recv[r].empty()) continue;
    impl_->recv_pending.emplace_back();
    check(MPI_Irecv(recv[r].data(), checked_int(recv[r].size(), "exchange"), MPI_DOUBLE, r, 71,
                    impl_->comm, &impl_->recv_pending.back()),
          "MPI_Irecv");
  }
  std::vector<MPI_Request>& sends = impl_->send_pending[impl_->send_gens++];
  for (int r = 0; r < size_; ++r) {
    if (r == rank_ || send[r].empty()) continue;
    sends.emplace_back();
    check(MPI_Isend(send[r].data(), checked_int(send[r].size(), "exchange"), MPI_DOUBLE, r, 71,
                    impl_->comm, &sends.back()),
          "MPI_Isend");
  }
}

namespace {
void wait_all(std::vector<MPI_Request>& req) {
  if (req.empty()) return;
  check(MPI_Waitall(static_cast<int>(req.size()), req.data(), MPI_STATUSES_IGNORE), "MPI_Waitall");
  req.clear();
}
}  // namespace

void Comm::exchange_wait_recv() const {
  if (impl_) wait_all(impl_->recv_pending);
}

void Comm::exchange_wait_send() const {
  if (!impl_) return;
  for (int g = 0; g < impl_->send_gens; ++g) wait_all(impl_->send_pending[g]);
  impl_->send_gens = 0;
}

void Comm::exchange_wait_send_older() const {
  if (!impl_ || impl_->send_gens < 2) return;
  wait_all(impl_->send_pending[0]);
  std::swap(impl_->send_pending[0], impl_->send_pending[1]);
  impl_->send_gens = 1;
}

void Comm::alltoallv_bytes(const std::vector<std::vector<char>>& send,
                           std::vector<std::vector<char>>& recv) const {
  if (send.size() != static_cast<std::size_t>(size_)) {
    throw Error("parallel: alltoallv needs one send buffer per rank");
  }
  if (!impl_) {
    recv = send;
    return;
  }
  std::vector<int> sc(size_), rc(size_), sd(size_), rd(size_);
  std::vector<char> sbuf;
  for (int r = 0; r < size_; ++r) {
    sc[r] = checked_int(send[r].size(), "exchange");
    sd[r] = checked_int(sbuf.size(), "exchange");
    sbuf.insert(sbuf.end(), send[r].begin(), send[r].end());
  }
  check(MPI_Alltoall(sc.data(), 1, MPI_INT, rc.data(), 1, MPI_INT, impl_->comm), "MPI_Alltoall");
  std::size_t total = 0;
  for (int r = 0; r < size_; ++r) {
    rd[r] = checked_int(total, "exchange");
    total += static_cast<std::size_t>(rc[r]);
  }
  std::vector<char> rbuf(total);
  check(MPI_Alltoallv(sbuf.data(), sc.data(), sd.data(), MPI_BYTE, rbuf.data(), rc.data(),
                      rd.data(), MPI_BYTE, impl_->comm),
        "MPI_Alltoallv");
  recv.assign(size_, {});
  for (int r = 0; r < size_; ++r)
    recv[r].assign(rbuf.begin() + rd[r], rbuf.begin() + rd[r] + rc[r]);
}

void Comm::broadcast_bytes(std::vector<char>& b, int from) const {
  if (!impl_) return;
  long long n = static_cast<long long>(b.size());
  check(MPI_Bcast(&n, 1, MPI_LONG_LONG, from, impl_->comm), "MPI_Bcast");
  b.resize(static_cast<std::size_t>(n));
  if (n > 0) {
    check(MPI_Bcast(b.data(), checked_int(b.size(), "broadcast"), MPI_BYTE, from, impl_->comm),
          "MPI_Bcast");
  }
}

#else  // serial backend

struct Comm::Impl {};

MpiSession::MpiSession(int*, char***) {}
MpiSession::~MpiSession() = default;
void MpiSession::abort(int code) {
  std::exit(code);
}
bool MpiSession::built_with_mpi() {
  return false;
}

Comm::Comm() = default;
Comm Comm::world() {
  return Comm();
}
void Comm::barrier() const {}
double Comm::max(double v) const {
  return v;
}
void Comm::max(double*, std::size_t) const {}
double Comm::min(double v) const {
  return v;
}
bool Comm::any(bool v) const {
  return v;
}
std::int64_t Comm::sum(std::int64_t v) const {
  return v;
}
void Comm::sum(std::int64_t*, std::size_t) const {}
void Comm::allgather_blocks(double*, const std::vector<std::size_t>&) const {}
void Comm::allgather_blocks(const std::vector<double*>&, const std::vector<std::size_t>&) const {}

template <class Buffer>
void Comm::gather_into(const void* data, std::size_t bytes, Buffer& buf,
                       std::vector<std::size_t>& counts) const {
  gather_own_bytes(data, bytes, buf, counts);
  (void)checked_int;
}

void Comm::exchange(const std::vector<std::vector<double>>& send,
                    std::vector<std::vector<double>>& recv) const {
  if (send.size() != 1 || recv.size() != 1)
    throw Error("parallel: exchange needs one send and one receive buffer per rank");
}

void Comm::exchange_begin(const std::vector<std::vector<double>>& send,
                          std::vector<std::vector<double>>& recv) const {
  exchange(send, recv);
}
void Comm::exchange_wait_recv() const {}
void Comm::exchange_wait_send() const {}
void Comm::exchange_wait_send_older() const {}

void Comm::alltoallv_bytes(const std::vector<std::vector<char>>& send,
                           std::vector<std::vector<char>>& recv) const {
  if (send.size() != 1) throw Error("parallel: alltoallv needs one send buffer per rank");
  recv = send;
}

void Comm::broadcast_bytes(std::vector<char>&, int) const {}

#endif

void Comm::allgatherv_into(const void* data, std::size_t bytes, std::vector<char>& buf,
                           std::vector<std::size_t>& counts) const {
  gather_into(data, bytes, buf, counts);
}

void Comm::allgatherv_into(const void* data, std::size_t bytes, AlignedVector<char>& buf,
                           std::vector<std::size_t>& counts) const {
  gather_into(data, bytes, buf, counts);
}

void Comm::allgatherv_bytes(const void* data, std::size_t bytes, std::vector<char>& out,
                            std::vector<std::size_t>& counts) const {
  out.clear();  // allgatherv_into grows it to the exact total
  allgatherv_into(data, bytes, out, counts);
}

void Comm::broadcast(std::string& s, int from) const {
  std::vector<char> b(s.begin(), s.end());
  broadcast_bytes(b, from);
  s.assign(b.begin(), b.end());
}

}  // namespace floes
