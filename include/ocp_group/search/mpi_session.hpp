#pragma once
// One MPI session per process (MPI_Init to MPI_Finalize) and the few operations the ocp_group
// command needs beyond the island model: transfers of byte strings, point to point and collective. Built only when
// OCP_GROUP_MPI is on; mpi.h stays out of the headers. Every MPI call's return code is checked and
// a failure becomes an MpiError naming the rank and the call.
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace ocp_group::mpi {

class MpiError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Throws MpiError("rank R of P: <call> failed: <MPI's message>") unless code is MPI_SUCCESS.
void check(int code, const char* call);

// True when this process was started by mpirun (or another launcher that sets OpenMPI's or PMIx's
// variables): then main() opens a Session; a plain `ocp_group` never touches MPI.
bool launched_by_mpirun();

class Session {
 public:
  Session(int* argc, char*** argv);  // MPI_Init; errors are returned, not fatal (MPI_ERRORS_RETURN)
  ~Session();                        // MPI_Finalize
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;
  int rank() const { return rank_; }
  int size() const { return size_; }
  // Ends every rank of the job at once (MPI_Abort), e.g. after an error on this one.
  [[noreturn]] void abort(int exit_code) const;
  // Rank 0's value of `value` on every rank (MPI_Bcast).
  int broadcast(int value) const;
  // The largest of every rank's `value` on every rank (MPI_Iallreduce, waited for without spinning).
  int maximum(int value) const;
  // Ends this rank with `exit_code` without MPI_Finalize, once every rank has agreed to (after a
  // signal): mpirun, when it is signalled itself, tears the job down and no longer answers the
  // MPI_Finalize of its ranks, which would wait there until its SIGKILL.
  [[noreturn]] void leave_without_finalize(int exit_code) const;

 private:
  int rank_ = 0, size_ = 1;
};

// Blocking point-to-point transfers of a byte string (length first, then the bytes).
void send_bytes(const std::string& bytes, int to, int tag);
std::string receive_bytes(int from, int tag);

// Collectives on byte strings over MPI_COMM_WORLD (every rank calls them, in the same order),
// waited for without spinning: rank 0's `bytes` on every rank (the others' argument is ignored);
// and every rank's `mine` on every rank, in order of rank.
std::string broadcast_bytes(std::string bytes);
std::vector<std::string> allgather_bytes(const std::string& mine);

// A little writer and reader of the byte strings ranks exchange: numbers and strings in order.
class ByteWriter {
 public:
  template <class T>
  ByteWriter& put(const T& value) {
    bytes_.append(reinterpret_cast<const char*>(&value), sizeof(T));
    return *this;
  }
  ByteWriter& put_string(const std::string& s);
  const std::string& bytes() const { return bytes_; }

 private:
  std::string bytes_;
};

class ByteReader {
 public:
  explicit ByteReader(const std::string& bytes) : bytes_(bytes) {}
  template <class T>
  T get() {
    T value;
    take(&value, sizeof(T));
    return value;
  }
  std::string get_string();

 private:
  void take(void* out, std::size_t n);
  const std::string& bytes_;
  std::size_t at_ = 0;
};

}  // namespace ocp_group::mpi
