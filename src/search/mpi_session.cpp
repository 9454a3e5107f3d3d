#include "ocp_group/search/mpi_session.hpp"

#include <mpi.h>

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <thread>

namespace ocp_group::mpi {

namespace {
std::string where() {
  int initialized = 0, finalized = 0, rank = -1, size = 0;
  MPI_Initialized(&initialized);
  MPI_Finalized(&finalized);
  if (initialized && !finalized) {
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    MPI_Comm_size(MPI_COMM_WORLD, &size);
    return "rank " + std::to_string(rank) + " of " + std::to_string(size);
  }
  return "this rank";
}
}  // namespace

void check(int code, const char* call) {
  if (code == MPI_SUCCESS) return;
  char text[MPI_MAX_ERROR_STRING];
  int length = 0;
  if (MPI_Error_string(code, text, &length) != MPI_SUCCESS) length = 0;
  throw MpiError(where() + ": " + call + " failed: " + (length > 0 ? std::string(text, length) : "error " + std::to_string(code)));
}

bool launched_by_mpirun() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK"})
    if (std::getenv(name)) return true;
  return false;
}

Session::Session(int* argc, char*** argv) {
  check(MPI_Init(argc, argv), "MPI_Init");
  check(MPI_Comm_set_errhandler(MPI_COMM_WORLD, MPI_ERRORS_RETURN), "MPI_Comm_set_errhandler");
  check(MPI_Comm_rank(MPI_COMM_WORLD, &rank_), "MPI_Comm_rank");
  check(MPI_Comm_size(MPI_COMM_WORLD, &size_), "MPI_Comm_size");
}

Session::~Session() {
  // A destructor cannot throw: a failed MPI_Finalize leaves nothing to clean up but is said.
  if (MPI_Finalize() != MPI_SUCCESS) std::fprintf(stderr, "ocp_group: rank %d of %d: MPI_Finalize failed\n", rank_, size_);
}

void Session::abort(int exit_code) const {
  MPI_Abort(MPI_COMM_WORLD, exit_code);
  std::_Exit(exit_code);  // MPI_Abort does not return; if it did, this rank still ends
}

int Session::broadcast(int value) const {
  check(MPI_Bcast(&value, 1, MPI_INT, 0, MPI_COMM_WORLD), "MPI_Bcast");
  return value;
}

int Session::maximum(int value) const {
  int out = value;
  MPI_Request request = MPI_REQUEST_NULL;
  check(MPI_Iallreduce(&value, &out, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD, &request), "MPI_Iallreduce");
  // Waits without spinning (a blocking MPI_Allreduce polls a core): the other ranks may wait here
  // through all of rank 0's refinement and writing.
  for (int done = 0;;) {
    check(MPI_Test(&request, &done, MPI_STATUS_IGNORE), "MPI_Test");
    if (done) return out;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
}

void Session::leave_without_finalize(int exit_code) const {
  std::fflush(stdout);
  std::fflush(stderr);
  std::_Exit(exit_code);
}

void send_bytes(const std::string& bytes, int to, int tag) {
  if (bytes.size() > static_cast<std::size_t>(std::numeric_limits<int>::max()))
    throw MpiError(where() + ": a message of " + std::to_string(bytes.size()) + " bytes is too long for one MPI_Send");
  const int length = static_cast<int>(bytes.size());
  check(MPI_Send(&length, 1, MPI_INT, to, tag, MPI_COMM_WORLD), "MPI_Send (length)");
  check(MPI_Send(bytes.data(), length, MPI_BYTE, to, tag, MPI_COMM_WORLD), "MPI_Send");
}

std::string receive_bytes(int from, int tag) {
  int length = 0;
  check(MPI_Recv(&length, 1, MPI_INT, from, tag, MPI_COMM_WORLD, MPI_STATUS_IGNORE), "MPI_Recv (length)");
  if (length < 0) throw MpiError(where() + ": MPI_Recv: a negative length from rank " + std::to_string(from));
  std::string bytes(static_cast<std::size_t>(length), '\0');
  check(MPI_Recv(bytes.data(), length, MPI_BYTE, from, tag, MPI_COMM_WORLD, MPI_STATUS_IGNORE), "MPI_Recv");
  return bytes;
}

ByteWriter& ByteWriter::put_string(const std::string& s) {
  put<std::uint64_t>(s.size());
  bytes_ += s;
  return *this;
}

std::string ByteReader::get_string() {
  const auto n = get<std::uint64_t>();
  if (n > bytes_.size() - at_) throw MpiError(where() + ": a message from another rank is cut short");
  std::string s = bytes_.substr(at_, n);
  at_ += n;
  return s;
}

void ByteReader::take(void* out, std::size_t n) {
  if (n > bytes_.size() - at_) throw MpiError(where() + ": a message from another rank is cut short");
  std::memcpy(out, bytes_.data() + at_, n);
  at_ += n;
}

}  // namespace ocp_group::mpi
