// The libsumo floor of a co-simulation (docs/performance.md, issue 16): a bare C++ loop that loads a
// .sumocfg through libsumo, steps it, and reads every person's position each step, nothing else. A
// co-simulation of the same configuration can cost no less; scripts/bench-cosim.py times the two side by
// side.
//
//   sumo_floor CONFIG.sumocfg --step-length S --seed N --end T [--reading MODE] [-- SUMO ARGS...]
//
// MODE is how positions are read (libsumo 1.15 has no bulk getter):
//   getters        Person::getIDList() then Person::getPosition(id) for each (what uavcosim does)
//   departed       the id list kept from Simulation::getDepartedPersonIDList()/getArrivedPersonIDList()
//                  (no 20,000-string copy per step; SUMO's order differs) then getPosition(id) for each
//   subscriptions  a VAR_POSITION subscription per person, read from getAllSubscriptionResults()
//   context        one context subscription (VAR_POSITION of every person within 1e7 m of the first)
//   check          no timing: every step, the departed/arrived-kept list (sorted, as uavcosim keeps it)
//                  against getIDList(); exits 1 at the first difference
// Prints one line: wall times of load, the stepping and the reading [s], steps and persons read.

#include <libsumo/libsumo.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <unordered_set>
#include <vector>

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

int usage() {
  std::fprintf(stderr,
               "usage: sumo_floor CONFIG.sumocfg --step-length S --seed N --end T "
               "[--reading getters|departed|subscriptions|context] [-- SUMO ARGS...]\n");
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) return usage();
  std::string config = argv[1], step_length = "0.1", seed = "42", reading = "getters";
  double end_s = 30.0;
  std::vector<std::string> extra;
  for (int a = 2; a < argc; ++a) {
    const std::string arg = argv[a];
    auto value = [&]() -> std::string {
      if (a + 1 >= argc) std::exit(usage());
      return argv[++a];
    };
    if (arg == "--step-length") step_length = value();
    else if (arg == "--seed") seed = value();
    else if (arg == "--end") end_s = std::atof(value().c_str());
    else if (arg == "--reading") reading = value();
    else if (arg == "--") {
      extra.assign(argv + a + 1, argv + argc);
      break;
    } else return usage();
  }
  if (reading != "getters" && reading != "departed" && reading != "subscriptions" && reading != "context" &&
      reading != "check")
    return usage();
  try {
    auto t = Clock::now();
    std::vector<std::string> args = {"-c", config, "--step-length", step_length, "--seed", seed,
                                     "--no-step-log", "true", "--duration-log.disable", "true"};
    args.insert(args.end(), extra.begin(), extra.end());
    libsumo::Simulation::load(args);
    const double load_s = since(t);
    double step_s = 0.0, read_s = 0.0, sink = 0.0;
    long steps = 0, read = 0;
    std::vector<std::string> ids;
    std::unordered_set<std::string> subscribed;
    std::string ego;
    while (libsumo::Simulation::getTime() < end_s - 1e-9) {
      t = Clock::now();
      libsumo::Simulation::step();
      step_s += since(t);
      ++steps;
      t = Clock::now();
      if (reading == "getters" || reading == "departed") {
        if (reading == "getters") {
          ids = libsumo::Person::getIDList();
        } else {
          for (std::string& id : libsumo::Simulation::getDepartedPersonIDList()) ids.push_back(std::move(id));
          const std::vector<std::string> gone = libsumo::Simulation::getArrivedPersonIDList();
          if (!gone.empty()) {
            const std::unordered_set<std::string> arrived(gone.begin(), gone.end());
            ids.erase(std::remove_if(ids.begin(), ids.end(), [&](const std::string& id) { return arrived.count(id) > 0; }),
                      ids.end());
          }
        }
        for (const std::string& id : ids) {
          const libsumo::TraCIPosition p = libsumo::Person::getPosition(id);
          sink += p.x + p.y;
        }
        read += static_cast<long>(ids.size());
      } else if (reading == "check") {
        std::vector<std::string> joined = libsumo::Simulation::getDepartedPersonIDList();
        std::vector<std::string> left = libsumo::Simulation::getArrivedPersonIDList();
        std::sort(left.begin(), left.end());
        std::erase_if(ids, [&](const std::string& id) { return std::binary_search(left.begin(), left.end(), id); });
        std::erase_if(joined, [&](const std::string& id) { return std::binary_search(left.begin(), left.end(), id); });
        ids.insert(ids.end(), joined.begin(), joined.end());
        std::sort(ids.begin(), ids.end());
        if (ids != libsumo::Person::getIDList()) {
          std::fprintf(stderr, "sumo_floor: at t = %g s the kept list (%zu) differs from getIDList (%zu)\n",
                       libsumo::Simulation::getTime(), ids.size(), libsumo::Person::getIDList().size());
          return 1;
        }
        read += static_cast<long>(ids.size());
      } else if (reading == "subscriptions") {
        for (const std::string& id : libsumo::Simulation::getDepartedPersonIDList()) {
          libsumo::Person::subscribe(id, {libsumo::VAR_POSITION});
          const libsumo::TraCIPosition p = libsumo::Person::getPosition(id);  // results come from the next step
          sink += p.x + p.y;
          ++read;
        }
        for (const auto& [id, vars] : libsumo::Person::getAllSubscriptionResults()) {
          const auto* p = dynamic_cast<const libsumo::TraCIPosition*>(vars.at(libsumo::VAR_POSITION).get());
          if (p) sink += p->x + p->y;
          ++read;
        }
      } else {  // context
        if (ego.empty()) {
          const std::vector<std::string> now = libsumo::Person::getIDList();
          if (!now.empty()) {
            ego = now.front();
            libsumo::Person::subscribeContext(ego, libsumo::CMD_GET_PERSON_VARIABLE, 1e7, {libsumo::VAR_POSITION});
          }
        } else {
          for (const auto& [id, vars] : libsumo::Person::getContextSubscriptionResults(ego)) {
            const auto* p = dynamic_cast<const libsumo::TraCIPosition*>(vars.at(libsumo::VAR_POSITION).get());
            if (p) sink += p->x + p->y;
            ++read;
          }
        }
      }
      read_s += since(t);
    }
    libsumo::Simulation::close();
    std::printf("load_s %.4f step_s %.4f read_s %.4f steps %ld persons_read %ld reading %s checksum %.6g\n", load_s,
                step_s, read_s, steps, read, reading.c_str(), sink);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sumo_floor: %s\n", e.what());
    return 1;
  }
  return 0;
}
