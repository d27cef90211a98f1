// The fingerprints of compare's and calibrate's journals and shards cover
// their inputs (tools/experiments/batch.hpp): shards of two worlds do not
// merge, a journal does not resume after its scenario, map or profile file
// changed, and the message names the file that differs; calibrate resumes
// from its journal to the bytes of an uninterrupted run, and refuses a
// journal of another setup.
#include <doctest/doctest.h>

#include <stdlib.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>
#include <vector>

#include "cli_support.hpp"
#include "tools/cli/version.hpp"

namespace {

using courier::testing::read_file;
using courier::testing::Result;
using courier::testing::run_courier;

// A fresh folder of its own (mkdtemp), removed with everything in it.
struct Scratch {
  std::filesystem::path dir;
  Scratch() {
    std::string name = (std::filesystem::temp_directory_path() / "courier_fingerprint_XXXXXX");
    REQUIRE(::mkdtemp(name.data()) != nullptr);
    dir = name;
  }
  Scratch(const Scratch&) = delete;
  Scratch& operator=(const Scratch&) = delete;
  ~Scratch() {
    std::error_code ec;
    std::filesystem::remove_all(dir, ec);
  }
  std::string operator/(const std::string& name) const { return (dir / name).string(); }
};

void write(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  out.close();
  REQUIRE(out.good());
}

// A 16 x 12 room, walls around; `blocked` cells of its first inner row walled too.
std::string room_map(int blocked) {
  std::string text = "type octile\nheight 12\nwidth 16\nmap\n";
  for (int y = 0; y < 12; ++y) {
    for (int x = 0; x < 16; ++x)
      text += x == 0 || x == 15 || y == 0 || y == 11 || (y == 1 && x <= blocked) ? '@' : '.';
    text += '\n';
  }
  return text;
}

// room.yaml on room.map, planned with profile.yaml (the standard profile, a copy).
struct Room {
  Scratch s;
  Room() {
    write(s / "room.map", room_map(0));
    write(s / "profile.yaml",
          read_file(std::string(COURIER_SOURCE_DIR) + "/scenarios/profiles/standard.yaml"));
    write(s / "room.yaml",
          "seed: 5\nworld: {map: room.map}\ndeliveries: 4\nprofile: {file: profile.yaml}\n");
  }
  std::vector<std::string> compare(std::vector<std::string> more) const {
    std::vector<std::string> args{"compare", s / "room.yaml", "--trials",
                                  "6",       "--schedulers",  "none,pr1"};
    args.insert(args.end(), more.begin(), more.end());
    return args;
  }
  // Two more cells of the room blocked: another world.
  void block_two_cells() const { write(s / "room.map", room_map(2)); }
};

// A journal as an interrupted run leaves it, made from shard 1 of 2.
std::string journal_of(const std::string& shard) {
  std::string text = read_file(shard);
  const std::size_t at = text.find("shard: 1/2");
  REQUIRE(at != std::string::npos);
  return text.replace(at, 10, "shard: 1/1");
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

}  // namespace

TEST_CASE("compare shards of two worlds do not merge: the error names the map that changed") {
  const Room room;
  REQUIRE(run_courier(room.compare({"--shard", "1/2", "--csv", room.s / "a.shard"})).status == 0);
  room.block_two_cells();
  REQUIRE(run_courier(room.compare({"--shard", "2/2", "--csv", room.s / "b.shard"})).status == 0);
  const Result r = run_courier(
      room.compare({"--merge", room.s / "a.shard", room.s / "b.shard", "--csv", room.s / "m.csv"}));
  CHECK(r.status == 2);
  CAPTURE(r.err);
  CHECK(contains(r.err, "a.shard:2:6: written by another job: the map file " + room.s / "room.map" +
                            " has changed"));
  CHECK_FALSE(std::filesystem::exists(room.s / "m.csv"));
  // Shard 1 computed again on the edited world merges.
  REQUIRE(run_courier(room.compare({"--shard", "1/2", "--csv", room.s / "a.shard"})).status == 0);
  CHECK(run_courier(room.compare({"--merge", room.s / "a.shard", room.s / "b.shard"})).status == 0);
}

TEST_CASE("a compare journal does not resume after the map was edited") {
  const Room room;
  REQUIRE(run_courier(room.compare({"--csv", room.s / "fresh.csv"})).status == 0);
  REQUIRE(run_courier(room.compare({"--shard", "1/2", "--csv", room.s / "half"})).status == 0);
  const std::string journal = journal_of(room.s / "half");
  write(room.s / "out.csv.partial", journal);
  // The journal of the room as it was resumes on it, to the fresh run's bytes.
  REQUIRE(run_courier(room.compare({"--csv", room.s / "out.csv"})).status == 0);
  CHECK(read_file(room.s / "out.csv") == read_file(room.s / "fresh.csv"));
  // After the edit it is refused, and kept as it was.
  write(room.s / "out.csv.partial", journal);
  room.block_two_cells();
  const Result refused = run_courier(room.compare({"--csv", room.s / "out.csv"}));
  CHECK(refused.status == 2);
  CAPTURE(refused.err);
  CHECK(contains(refused.err, "out.csv.partial:2:6: written by another job: the map file " +
                                  room.s / "room.map" + " has changed"));
  CHECK(contains(refused.err, "remove the journal to start afresh"));
  CHECK(read_file(room.s / "out.csv.partial") == journal);
  CHECK(read_file(room.s / "out.csv") == read_file(room.s / "fresh.csv"));  // not overwritten
}

TEST_CASE("a changed profile file or scenario the job names is caught, and so are options") {
  const Room room;
  REQUIRE(run_courier(room.compare({"--shard", "1/2", "--csv", room.s / "a.shard"})).status == 0);
  REQUIRE(run_courier(room.compare({"--shard", "2/2", "--csv", room.s / "b.shard"})).status == 0);
  const std::vector<std::string> merge{"--merge", room.s / "a.shard", room.s / "b.shard"};
  REQUIRE(run_courier(room.compare(merge)).status == 0);
  // The profile's first breakpoint raised: another profile, the same scenario text.
  const std::string profile = read_file(room.s / "profile.yaml");
  std::string raised = profile;
  const std::size_t at = raised.find("[0, 2.929666574105936]");
  REQUIRE(at != std::string::npos);
  write(room.s / "profile.yaml", raised.replace(at, 22, "[0, 3.1]"));
  Result r = run_courier(room.compare(merge));
  CHECK(r.status == 2);
  CHECK(contains(r.err, "the profile file " + room.s / "profile.yaml" + " has changed"));
  write(room.s / "profile.yaml", profile);
  REQUIRE(run_courier(room.compare(merge)).status == 0);
  // A file the profile file names in turn (`profile: {file: ...}`), and a tour profile file.
  write(room.s / "outer.yaml", "profile: {file: profile.yaml}\n");
  write(room.s / "room.yaml",
        "seed: 5\nworld: {map: room.map}\ndeliveries: 4\nprofile: {file: outer.yaml}\n"
        "tour_profile: {file: profile.yaml}\n");
  r = run_courier(room.compare(merge));
  CHECK(r.status == 2);
  CHECK(contains(r.err, "the scenario file " + room.s / "room.yaml" + " has changed"));
  CHECK(contains(r.err, "the profile file " + room.s / "outer.yaml" + " is an input now"));
  REQUIRE(run_courier(room.compare({"--shard", "1/2", "--csv", room.s / "a.shard"})).status == 0);
  REQUIRE(run_courier(room.compare({"--shard", "2/2", "--csv", room.s / "b.shard"})).status == 0);
  REQUIRE(run_courier(room.compare(merge)).status == 0);
  write(room.s / "profile.yaml", raised);
  r = run_courier(room.compare(merge));
  CHECK(r.status == 2);
  CHECK(contains(r.err, "the profile file " + room.s / "profile.yaml" + " has changed"));
  CHECK_FALSE(contains(r.err, "outer.yaml has changed"));
  // Options: named with both values.
  r = run_courier({"compare", room.s / "room.yaml", "--trials", "6", "--schedulers", "none",
                   "--merge", room.s / "a.shard", room.s / "b.shard"});
  CHECK(r.status == 2);
  CHECK(contains(r.err, "schedulers none,pr1 in the file, none now"));
}

TEST_CASE("journals and shards of an older format or another version are refused, saying so") {
  const Room room;
  REQUIRE(run_courier(room.compare({"--shard", "1/2", "--csv", room.s / "half"})).status == 0);
  const std::string journal = journal_of(room.s / "half");
  // What compare wrote before its fingerprint named the input files.
  std::string old = journal;
  const std::size_t job = old.find("job: ") + 5;
  old.replace(job, old.find('\n', job) - job,
              "compare v3 scenarios=" + room.s / "room.yaml" +
                  "#0123456789abcdef, trials=6 seed=own cost=own schedulers=none,pr1");
  write(room.s / "out.csv.partial", old);
  Result r = run_courier(room.compare({"--csv", room.s / "out.csv"}));
  CHECK(r.status == 2);
  CHECK(contains(r.err,
                 "its job is `compare v3`, this one `compare v5` (another command, or an "
                 "older format)"));
  // Another version of courier.
  std::string other = journal;
  const std::string version = std::string("courier=") + courier::kCourierVersion + "\n";
  REQUIRE(other.find(version) != std::string::npos);
  other.replace(other.find(version), version.size(), "courier=0.0-old\n");
  write(room.s / "out.csv.partial", other);
  r = run_courier(room.compare({"--csv", room.s / "out.csv"}));
  CHECK(r.status == 2);
  CHECK(contains(r.err,
                 std::string("courier 0.0-old in the file, ") + courier::kCourierVersion + " now"));
  CHECK(run_courier({"--version"}).out ==
        std::string("courier ") + courier::kCourierVersion + "\n");
}

TEST_CASE(
    "an interrupted calibrate resumes from its journal to the bytes of an uninterrupted run") {
  Scratch s;
  const std::vector<std::string> base{
      "calibrate", "--legs", "60", "--tour-trials", "4", "--max-locations", "12", "--seed", "3"};
  auto with = [&](std::vector<std::string> more) {
    std::vector<std::string> args = base;
    args.insert(args.end(), more.begin(), more.end());
    return args;
  };
  REQUIRE(run_courier(with({"--out", s / "whole.yaml"})).status == 0);
  // An interrupted run's journal: the first units of shard 1/2 as journaled
  // records of the whole job, its last line cut mid-record.
  REQUIRE(run_courier(with({"--shard", "1/2", "--out", s / "half"})).status == 0);
  const std::string half = journal_of(s / "half");
  std::size_t cut = 0;
  for (int line = 0; line < 4 + 9; ++line) cut = half.find('\n', cut) + 1;  // header, 9 units
  const std::string next = half.substr(cut, half.find('\n', cut) - cut);
  const std::string journal = half.substr(0, cut) + next.substr(0, next.size() / 2);
  write(s / "resumed.yaml.partial", journal);
  Result r = run_courier(with({"--out", s / "resumed.yaml"}));
  REQUIRE(r.status == 0);
  CHECK(read_file(s / "resumed.yaml") == read_file(s / "whole.yaml"));
  CHECK_FALSE(std::filesystem::exists(s / "resumed.yaml.partial"));
  // The journal is read, not recomputed: a record changed in it changes the profile.
  std::string marked = journal;
  std::size_t planned = marked.find("\n0\t") + 3;  // unit 0: legs, distance, planned length, ...
  planned = marked.find(' ', marked.find(' ', planned) + 1) + 1;
  marked.replace(planned, marked.find(' ', planned) - planned, "1000");
  write(s / "marked.yaml.partial", marked);
  REQUIRE(run_courier(with({"--out", s / "marked.yaml"})).status == 0);
  CHECK(read_file(s / "marked.yaml") != read_file(s / "whole.yaml"));
  // A journal of another setup is refused, naming what differs.
  write(s / "other.yaml.partial", journal);
  std::vector<std::string> seed4 = base;
  seed4.back() = "4";
  seed4.insert(seed4.end(), {"--out", s / "other.yaml"});
  r = run_courier(seed4);
  CHECK(r.status == 2);
  CAPTURE(r.err);
  CHECK(contains(r.err,
                 "other.yaml.partial:2:6: written by another job: seed 3 in the file, 4 now; "
                 "remove the journal to start afresh"));
  CHECK(read_file(s / "other.yaml.partial") == journal);
}

TEST_CASE("a calibrate --scenario journal is refused after the scenario's map was edited") {
  const Room room;
  const std::vector<std::string> args{"calibrate", "--scenario", room.s / "room.yaml",
                                      "--legs",    "60",         "--tour-trials",
                                      "4",         "--out",      room.s / "room-profile.yaml"};
  REQUIRE(run_courier(args).status == 0);
  const std::string whole = read_file(room.s / "room-profile.yaml");
  std::vector<std::string> shard = args;
  shard.back() = room.s / "half";
  shard.insert(shard.end(), {"--shard", "1/2"});
  REQUIRE(run_courier(shard).status == 0);
  const std::string journal = journal_of(room.s / "half");
  write(room.s / "room-profile.yaml.partial", journal);
  REQUIRE(run_courier(args).status == 0);
  CHECK(read_file(room.s / "room-profile.yaml") == whole);
  write(room.s / "room-profile.yaml.partial", journal);
  room.block_two_cells();
  const Result r = run_courier(args);
  CHECK(r.status == 2);
  CAPTURE(r.err);
  CHECK(contains(r.err, "the map file " + room.s / "room.map" + " has changed"));
}
