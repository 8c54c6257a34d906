// Decode cost of agent-port messages, against a tokenize-only pass over the same bytes (the
// lower bound any decoder has to pay). Run: build/release/bench/server_bridge/bench_decode
//
// Messages: a full cycle message captured from rcssserver3d 0.7.3 (type 4, See with 4 players,
// 17 lines, FRP with toes), and a See with all 22 players, built from the real message by
// repeating its P entries with other ids (no 22-player capture exists in the fixtures).
#include <benchmark/benchmark.h>

#include <fstream>
#include <sstream>
#include <string>

#include "server_bridge/codec/sexp_parser.hpp"
#include "server_bridge/percept/percept_decoder.hpp"

namespace {

std::string golden(const std::string& name) {
  std::ifstream in(std::string(SSL_TEST_FIXTURES) + "/rcssserver3d-0.7.3/messages/" + name + ".sexp", std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

const std::string& full_cycle() {
  static const std::string m = golden("frp_both_feet_L4_type4");
  return m;
}

// The real message with its See widened to 22 players of two teams.
const std::string& see_22_players() {
  static const std::string m = [] {
    std::string base = golden("frp_both_feet_L4_type4");
    const auto p_start = base.find("(P (team TeamB) (id 1)");
    const auto p_end = base.find(") (P ", p_start) + 1;
    const std::string player = base.substr(p_start, p_end - p_start);  // one player with all five parts
    std::string players;
    for (int team = 0; team < 2; ++team) {
      for (int id = 1; id <= 11; ++id) {
        std::string p = player;
        p.replace(p.find("TeamB"), 5, team == 0 ? "TeamA" : "TeamB");
        p.replace(p.find("(id 1)"), 6, "(id " + std::to_string(id) + ")");
        players += " " + p;
      }
    }
    const auto see = base.find("(See ");
    const auto first_p = base.find(" (P ", see);
    const auto first_l = base.find(" (L ", see);
    std::string out = base.substr(0, first_p) + players + base.substr(first_l);
    return out;
  }();
  return m;
}

void BM_TokenizeOnly(benchmark::State& state, const std::string* msg) {
  for (auto _ : state) benchmark::DoNotOptimize(ssl::server_bridge::count_sexp_tokens(*msg));
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * msg->size()));
}

void BM_Parse(benchmark::State& state, const std::string* msg) {
  ssl::server_bridge::SexpDocument doc;
  for (auto _ : state) benchmark::DoNotOptimize(doc.parse(*msg));
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * msg->size()));
}

void BM_Decode(benchmark::State& state, const std::string* msg) {
  ssl::server_bridge::PerceptDecoder decoder;
  ssl::server_bridge::Percept percept;
  if (decoder.decode(*msg, percept)) {
    state.SkipWithError("message does not decode");
    return;
  }
  for (auto _ : state) {
    benchmark::DoNotOptimize(decoder.decode(*msg, percept));
    benchmark::ClobberMemory();
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * msg->size()));
  state.counters["bytes"] = static_cast<double>(msg->size());
  state.counters["players"] = percept.vision ? static_cast<double>(percept.vision->players.size()) : 0;
}

BENCHMARK_CAPTURE(BM_TokenizeOnly, full_cycle, &full_cycle());
BENCHMARK_CAPTURE(BM_Parse, full_cycle, &full_cycle());
BENCHMARK_CAPTURE(BM_Decode, full_cycle, &full_cycle());
BENCHMARK_CAPTURE(BM_TokenizeOnly, see_22_players, &see_22_players());
BENCHMARK_CAPTURE(BM_Parse, see_22_players, &see_22_players());
BENCHMARK_CAPTURE(BM_Decode, see_22_players, &see_22_players());

}  // namespace

BENCHMARK_MAIN();
