#include "ocp_group/optimizer/thread_islands.hpp"

#include <atomic>
#include <barrier>
#include <exception>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>

namespace ocp_group {

namespace {

// What the islands post for one another after each generation.
struct Board {
  explicit Board(int islands) : stops(islands), emigrants(islands), failed(islands), sync(islands) {}
  std::vector<std::optional<SomaStop>> stops;
  std::vector<std::vector<Migrant>> emigrants;
  std::vector<std::atomic<bool>> failed;  // the island threw and left the board
  std::barrier<> sync;
};

class ThreadMigration final : public Migration {
 public:
  ThreadMigration(Board& board, int island, int islands, const IslandSettings& settings)
      : board_(board), island_(island), islands_(islands), settings_(settings) {}
  int island() const override { return island_; }

  std::optional<SomaStop> after_generation(int generation, std::optional<SomaStop> own,
                                           IslandPopulation population) override {
    const bool migrating = settings_.migrates_after(generation);
    board_.stops[island_] = own;
    if (migrating) board_.emigrants[island_] = best_migrants(population, settings_.migrants);
    board_.sync.arrive_and_wait();
    std::optional<SomaStop> agreed;
    for (int i = 0; i < islands_ && !agreed; ++i)
      if (board_.failed[i].load()) agreed = SomaStop::kInterrupted;
      else if (board_.stops[i]) agreed = board_.stops[i];
    if (!agreed && migrating) {
      std::vector<Migrant> arrivals;
      for (int from : incoming_islands(settings_.topology, island_, islands_))
        arrivals.insert(arrivals.end(), board_.emigrants[from].begin(), board_.emigrants[from].end());
      admit_migrants(population, arrivals, settings_.migrants);
    }
    board_.sync.arrive_and_wait();  // no island posts again before every island has read
    return agreed;
  }

 private:
  Board& board_;
  int island_, islands_;
  const IslandSettings& settings_;
};

}  // namespace

std::vector<SomaResult> evolve_islands(const ModifiedSoma& soma, const Objective& objective, const SearchSpace& space,
                                       int islands, const IslandSettings& settings) {
  if (islands < 1) throw std::invalid_argument("islands must be >= 1, got " + std::to_string(islands));
  if (std::string why; !settings.IsValid(&why)) throw std::invalid_argument("invalid island settings: " + why);
  if (settings.migrants >= soma.options().population)
    throw std::invalid_argument("islands.migrants (" + std::to_string(settings.migrants) +
                                ") must be below the population (" + std::to_string(soma.options().population) + ")");
  Board board(islands);
  std::vector<SomaResult> results(islands);
  std::vector<std::exception_ptr> errors(islands);
  std::vector<std::thread> threads;
  for (int i = 0; i < islands; ++i)
    threads.emplace_back([&, i] {
      ThreadMigration migration(board, i, islands, settings);
      try {
        results[i] = soma.evolve(objective, space, {}, {}, {}, &migration);
      } catch (...) {
        errors[i] = std::current_exception();
        board.failed[i] = true;
        board.sync.arrive_and_drop();  // the others see `failed` at their next generation
      }
    });
  for (std::thread& t : threads) t.join();
  for (const std::exception_ptr& e : errors)
    if (e) std::rethrow_exception(e);
  return results;
}

}  // namespace ocp_group
