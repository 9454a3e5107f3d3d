#include "ocp_group/search/mpi_islands.hpp"

#include <mpi.h>

#include <chrono>
#include <string>

namespace ocp_group::mpi {

namespace {

constexpr int kTagMigration = 1;
constexpr int kTagGather = 2;

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

void put_vector(ByteWriter& w, const Eigen::VectorXd& v) {
  w.put<std::int64_t>(v.size());
  for (Eigen::Index i = 0; i < v.size(); ++i) w.put<double>(v[i]);
}

Eigen::VectorXd get_vector(ByteReader& r) {
  const auto n = r.get<std::int64_t>();
  if (n < 0 || n > (1 << 24)) throw MpiError("a vector of " + std::to_string(n) + " components from another rank");
  Eigen::VectorXd v(n);
  for (Eigen::Index i = 0; i < n; ++i) v[i] = r.get<double>();
  return v;
}

}  // namespace

MpiIslands::MpiIslands(const Session& session, const IslandSettings& settings, int dimension, bool spread_refinement,
                       const IslandFaults& faults)
    : session_(session), settings_(settings), dimension_(dimension), spread_refinement_(spread_refinement),
      tasks_(session, faults.before_task), after_generation_(faults.after_generation) {}

std::optional<SomaStop> MpiIslands::after_generation(int generation, std::optional<SomaStop> own,
                                                     IslandPopulation population) {
  if (after_generation_) after_generation_(session_.rank(), session_.size(), generation);
  const auto start = std::chrono::steady_clock::now();
  // Every rank learns every rank's wish; the lowest rank that stops decides for all.
  int code = own ? static_cast<int>(*own) : -1;
  std::vector<int> codes(session_.size());
  check(MPI_Allgather(&code, 1, MPI_INT, codes.data(), 1, MPI_INT, MPI_COMM_WORLD), "MPI_Allgather (stop agreement)");
  std::optional<SomaStop> agreed;
  for (int c : codes)
    if (c >= 0) {
      agreed = static_cast<SomaStop>(c);
      break;
    }
  if (!agreed && session_.size() > 1 && settings_.migrates_after(generation)) migrate(population, generation);
  communication_seconds_ += seconds_since(start);
  return agreed;
}

void MpiIslands::migrate(IslandPopulation& population, int generation) {
  const int P = session_.size(), me = session_.rank(), k = settings_.migrants, d = dimension_;
  const int per = 2 * d + 1;  // value, position, historical vector
  std::vector<double> out;
  out.reserve(static_cast<std::size_t>(k) * per);
  for (const Migrant& m : best_migrants(population, k)) {
    out.push_back(m.value);
    out.insert(out.end(), m.q.data(), m.q.data() + d);
    out.insert(out.end(), m.historical.data(), m.historical.data() + d);
  }
  if (static_cast<int>(out.size()) != k * per)
    throw MpiError("rank " + std::to_string(me) + ": the population holds fewer than " + std::to_string(k) + " migrants");
  const int count = k * per;
  std::vector<double> in;
  const bool ring = settings_.topology == IslandTopology::kRing;
  if (ring) {
    in.resize(count);
    check(MPI_Sendrecv(out.data(), count, MPI_DOUBLE, (me + 1) % P, kTagMigration, in.data(), count, MPI_DOUBLE,
                       (me + P - 1) % P, kTagMigration, MPI_COMM_WORLD, MPI_STATUS_IGNORE),
          "MPI_Sendrecv (migration)");
    bytes_per_migration_ = static_cast<long long>(count) * sizeof(double);
  } else {
    in.resize(static_cast<std::size_t>(count) * P);
    check(MPI_Allgather(out.data(), count, MPI_DOUBLE, in.data(), count, MPI_DOUBLE, MPI_COMM_WORLD),
          "MPI_Allgather (migration)");
    bytes_per_migration_ = static_cast<long long>(count) * sizeof(double) * (P - 1);
  }
  std::vector<Migrant> arrivals;
  for (int from : incoming_islands(settings_.topology, me, P)) {
    const double* block = ring ? in.data() : in.data() + static_cast<std::size_t>(from) * count;
    for (int i = 0; i < k; ++i) {
      const double* m = block + static_cast<std::size_t>(i) * per;
      arrivals.push_back({m[0], Eigen::Map<const Eigen::VectorXd>(m + 1, d), Eigen::Map<const Eigen::VectorXd>(m + 1 + d, d)});
    }
  }
  admit_migrants(population, arrivals, k);
  ++migrations_;
  (void)generation;
}

bool MpiIslands::gather(SomaResult& search, std::vector<RouteArchive::Entry>& candidates, IslandReport& report) {
  const auto start = std::chrono::steady_clock::now();
  const int P = session_.size(), me = session_.rank();
  std::vector<double> best(P);
  std::vector<long long> evaluations(P);
  long long own_evaluations = search.evaluations;
  check(MPI_Gather(&search.best_value, 1, MPI_DOUBLE, best.data(), 1, MPI_DOUBLE, 0, MPI_COMM_WORLD),
        "MPI_Gather (best values)");
  check(MPI_Gather(&own_evaluations, 1, MPI_LONG_LONG, evaluations.data(), 1, MPI_LONG_LONG, 0, MPI_COMM_WORLD),
        "MPI_Gather (evaluations)");
  int winner = 0;  // the lowest value, the lowest rank among equals: rank 0 decides for all
  for (int i = 1; me == 0 && i < P; ++i)
    if (best[i] < best[winner]) winner = i;
  check(MPI_Bcast(&winner, 1, MPI_INT, 0, MPI_COMM_WORLD), "MPI_Bcast (best island)");
  if (me != 0) {
    ByteWriter w;
    if (me == winner) {
      put_vector(w, search.best);
      w.put<double>(search.best_value).put<int>(search.restarts).put<int>(search.threads);
      w.put<int>(static_cast<int>(search.stop)).put<double>(search.wall_seconds).put_string(search.message);
      w.put<std::int64_t>(static_cast<std::int64_t>(search.log.size()));
      for (const GenerationRecord& g : search.log)
        w.put<int>(g.generation).put<long long>(g.evaluations).put<double>(g.best).put<double>(g.median).put<double>(g.wall_seconds);
    }
    w.put<std::int64_t>(static_cast<std::int64_t>(candidates.size()));
    for (const RouteArchive::Entry& e : candidates) {
      w.put_string(e.route).put<double>(e.value);
      put_vector(w, e.q);
    }
    send_bytes(w.bytes(), 0, kTagGather);
    communication_seconds_ += seconds_since(start);
    return false;
  }
  const double own_search_seconds = search.wall_seconds;
  for (int r = 1; r < P; ++r) {
    const std::string bytes = receive_bytes(r, kTagGather);
    ByteReader in(bytes);
    if (r == winner) {
      search.best = get_vector(in);
      search.best_value = in.get<double>();
      search.restarts = in.get<int>();
      search.threads = in.get<int>();
      search.stop = static_cast<SomaStop>(in.get<int>());
      search.wall_seconds = in.get<double>();
      search.message = in.get_string();
      search.log.resize(static_cast<std::size_t>(in.get<std::int64_t>()));
      for (GenerationRecord& g : search.log) {
        g.generation = in.get<int>();
        g.evaluations = in.get<long long>();
        g.best = in.get<double>();
        g.median = in.get<double>();
        g.wall_seconds = in.get<double>();
      }
    }
    const auto n = in.get<std::int64_t>();
    for (std::int64_t i = 0; i < n; ++i) {
      RouteArchive::Entry e;
      e.route = in.get_string();
      e.value = in.get<double>();
      e.q = get_vector(in);
      candidates.push_back(std::move(e));
    }
  }
  search.evaluations = 0;
  for (long long e : evaluations) search.evaluations += e;
  search.message += " (island " + std::to_string(winner) + " of " + std::to_string(P) + ", " +
                    std::to_string(search.evaluations) + " evaluations on all islands)";
  communication_seconds_ += seconds_since(start);
  report.ran = true;
  report.islands = P;
  report.settings = settings_;
  report.best_island = winner;
  report.best_values = best;
  report.evaluations = evaluations;
  report.migrations = migrations_;
  report.bytes_per_migration = bytes_per_migration_;
  report.communication_seconds = communication_seconds_;
  report.search_seconds = own_search_seconds + seconds_since(start);
  return true;
}

}  // namespace ocp_group::mpi
