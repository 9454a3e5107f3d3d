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

// Waits for a non-blocking operation without spinning (a blocking collective polls a core): the
// other ranks may wait through all of rank 0's refinement and writing, or through another rank's
// solve, on a machine whose cores the solving ranks need.
void wait_for(MPI_Request& request, const char* call) {
  for (int done = 0;;) {
    check(MPI_Test(&request, &done, MPI_STATUS_IGNORE), call);
    if (done) return;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
}

int message_length(std::size_t bytes, const char* call) {
  if (bytes > static_cast<std::size_t>(std::numeric_limits<int>::max()))
    throw MpiError(where() + ": a message of " + std::to_string(bytes) + " bytes is too long for one " + call);
  return static_cast<int>(bytes);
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
  wait_for(request, "MPI_Test (MPI_Iallreduce)");
  return out;
}

void Session::leave_without_finalize(int exit_code) const {
  std::fflush(stdout);
  std::fflush(stderr);
  std::_Exit(exit_code);
}

void send_bytes(const std::string& bytes, int to, int tag) {
  const int length = message_length(bytes.size(), "MPI_Send");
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

std::string broadcast_bytes(std::string bytes) {
  int rank = 0;
  check(MPI_Comm_rank(MPI_COMM_WORLD, &rank), "MPI_Comm_rank");
  int length = rank == 0 ? message_length(bytes.size(), "MPI_Ibcast") : 0;
  MPI_Request request = MPI_REQUEST_NULL;
  check(MPI_Ibcast(&length, 1, MPI_INT, 0, MPI_COMM_WORLD, &request), "MPI_Ibcast (length)");
  wait_for(request, "MPI_Test (MPI_Ibcast of the length)");
  if (length < 0) throw MpiError(where() + ": MPI_Ibcast: a negative length from rank 0");
  bytes.resize(static_cast<std::size_t>(length));
  check(MPI_Ibcast(bytes.data(), length, MPI_BYTE, 0, MPI_COMM_WORLD, &request), "MPI_Ibcast");
  wait_for(request, "MPI_Test (MPI_Ibcast)");
  return bytes;
}

std::vector<std::string> allgather_bytes(const std::string& mine) {
  int size = 1;
  check(MPI_Comm_size(MPI_COMM_WORLD, &size), "MPI_Comm_size");
  int length = message_length(mine.size(), "MPI_Iallgatherv");
  std::vector<int> lengths(static_cast<std::size_t>(size)), offsets(static_cast<std::size_t>(size));
  MPI_Request request = MPI_REQUEST_NULL;
  check(MPI_Iallgather(&length, 1, MPI_INT, lengths.data(), 1, MPI_INT, MPI_COMM_WORLD, &request),
        "MPI_Iallgather (lengths)");
  wait_for(request, "MPI_Test (MPI_Iallgather of the lengths)");
  std::size_t total = 0;
  for (int r = 0; r < size; ++r) {
    if (lengths[r] < 0) throw MpiError(where() + ": MPI_Iallgather: a negative length from rank " + std::to_string(r));
    offsets[r] = message_length(total, "MPI_Iallgatherv");
    total += static_cast<std::size_t>(lengths[r]);
  }
  message_length(total, "MPI_Iallgatherv");
  std::string all(total, '\0');
  check(MPI_Iallgatherv(mine.data(), length, MPI_BYTE, all.data(), lengths.data(), offsets.data(), MPI_BYTE,
                        MPI_COMM_WORLD, &request),
        "MPI_Iallgatherv");
  wait_for(request, "MPI_Test (MPI_Iallgatherv)");
  std::vector<std::string> out;
  for (int r = 0; r < size; ++r) out.push_back(all.substr(static_cast<std::size_t>(offsets[r]), static_cast<std::size_t>(lengths[r])));
  return out;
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
