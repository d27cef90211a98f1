#include "tools/experiments/batch.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <charconv>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <cstring>
#include <deque>
#include <exception>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "sim/input_error.hpp"
#include "tools/io/json.hpp"
#include "tools/io/text_file.hpp"

namespace courier {
namespace {

constexpr const char* kMagic = "# courier batch v1";

std::string header(const std::string& fingerprint, std::size_t count, Shard s) {
  return fmt::format("{}\njob: {}\nunits: {}\nshard: {}/{}\n", kMagic, fingerprint, count,
                     s.index + 1, s.count);
}

// A journal or shard file: its records by index. `complete` requires the last
// line to end in a newline (a journal's unfinished last line is dropped).
struct BatchFile {
  std::vector<std::pair<std::size_t, std::string>> records;
  Shard shard;
};

BatchFile read_batch_file(const std::string& path, const std::string& fingerprint,
                          std::size_t count, bool complete) {
  std::string text = read_text_file(path, "batch file", kMaxJournalBytes);
  if (!text.empty() && text.back() != '\n') {
    if (complete) throw InputError(path, 0, 0, "truncated: the last line has no newline");
    text.erase(text.rfind('\n') == std::string::npos ? 0 : text.rfind('\n') + 1);
  }
  std::istringstream lines(text);
  std::string line;
  int number = 0;
  auto expect = [&](const std::string& prefix) {
    ++number;
    if (!std::getline(lines, line) || line.rfind(prefix, 0) != 0)
      throw InputError(path, number, 1, "expected `" + prefix + "...`: not a courier batch file");
    return line.substr(prefix.size());
  };
  expect(kMagic);
  const std::string job = expect("job: ");
  if (job != fingerprint)
    throw InputError(path, number, 6,
                     "written by another job:\n  file: " + job + "\n  this: " + fingerprint);
  if (expect("units: ") != std::to_string(count))
    throw InputError(path, number, 8, "written for another number of units");
  BatchFile file;
  const std::string shard = expect("shard: ");
  try {
    file.shard = parse_shard(shard);
  } catch (const std::invalid_argument& e) {
    throw InputError(path, number, 8, e.what());
  }
  const UnitRange range = shard_range(count, file.shard);
  while (std::getline(lines, line)) {
    ++number;
    const std::size_t tab = line.find('\t');
    std::size_t index = 0;
    std::size_t used = 0;
    try {
      index = std::stoull(line.substr(0, tab), &used);
    } catch (const std::exception&) {
      used = std::string::npos;
    }
    if (tab == std::string::npos || used != tab)
      throw InputError(path, number, 1, "expected `index<TAB>record`");
    if (index < range.first || index >= range.last)
      throw InputError(path, number, 1,
                       fmt::format("unit {} is outside the shard's range {}..{}", index,
                                   range.first, range.last - 1));
    file.records.emplace_back(index, line.substr(tab + 1));
  }
  return file;
}

void draw_progress(std::ostream& out, const std::string& name, std::size_t done, std::size_t total,
                   double seconds) {
  constexpr int width = 30;
  const double f = total ? static_cast<double>(done) / static_cast<double>(total) : 1.0;
  const int filled = static_cast<int>(f * width);
  const double left =
      done ? seconds * static_cast<double>(total - done) / static_cast<double>(done) : 0;
  out << fmt::format("\r[{:<{}}] {}/{} {} {:3.0f}%  {:.0f} s elapsed, ~{:.0f} s left ",
                     std::string(static_cast<std::size_t>(filled), '#'), width, done, total, name,
                     100 * f, seconds, left)
      << std::flush;
}

}  // namespace

Shard parse_shard(const std::string& text) {
  const std::size_t slash = text.find('/');
  std::size_t i = 0, n = 0, used_i = 0, used_n = 0;
  try {
    if (slash != std::string::npos) {
      i = std::stoull(text.substr(0, slash), &used_i);
      n = std::stoull(text.substr(slash + 1), &used_n);
    }
  } catch (const std::exception&) {
    used_i = 0;
  }
  if (slash == std::string::npos || used_i != slash || used_n != text.size() - slash - 1 || n < 1 ||
      i < 1 || i > n || text[0] == '-' || text[slash + 1] == '-')
    throw std::invalid_argument("shard `" + text + "`: expected i/N with 1 <= i <= N");
  return {i - 1, n};
}

UnitRange shard_range(std::size_t count, Shard s) {
  // Contiguous, sizes differing by at most one; s.count may exceed count.
  return {count * s.index / s.count, count * (s.index + 1) / s.count};
}

std::vector<std::string> run_batch(std::size_t count,
                                   const std::function<std::string(std::size_t)>& unit,
                                   const BatchOptions& o) {
  const UnitRange range = shard_range(count, o.shard);
  const std::size_t size = range.last - range.first;
  std::vector<std::optional<std::string>> records(size);

  // Resume: what an earlier run of the same job finished.
  std::string kept = header(o.fingerprint, count, o.shard);
  if (!o.journal.empty() && std::filesystem::exists(o.journal)) {
    const BatchFile old = read_batch_file(o.journal, o.fingerprint, count, false);
    if (old.shard.index != o.shard.index || old.shard.count != o.shard.count)
      throw InputError(o.journal, 4, 8, "journal of another shard");
    for (const auto& [index, record] : old.records) {
      if (records[index - range.first]) continue;  // a duplicate line: same unit, same record
      records[index - range.first] = record;
      kept += fmt::format("{}\t{}\n", index, record);
    }
  }
  std::FILE* journal = nullptr;
  if (!o.journal.empty()) {
    write_file_atomically(o.journal, kept);  // drops an unfinished last line
    journal = std::fopen(o.journal.c_str(), "ab");
    if (!journal)
      throw InputError(o.journal, 0, 0, "cannot append: " + std::string(std::strerror(errno)));
  }

  std::vector<std::size_t> pending;
  for (std::size_t i = 0; i < size; ++i)
    if (!records[i]) pending.push_back(range.first + i);

  std::mutex mutex;
  std::condition_variable ready;
  std::deque<std::pair<std::size_t, std::string>> finished;
  std::exception_ptr failure;
  std::atomic<std::size_t> next{0};
  std::atomic<bool> stop{false};
  auto work = [&] {
    for (;;) {
      const std::size_t k = next.fetch_add(1);
      if (k >= pending.size() || stop) return;
      try {
        std::string record = unit(pending[k]);
        const std::lock_guard lock(mutex);
        finished.emplace_back(pending[k], std::move(record));
      } catch (...) {
        const std::lock_guard lock(mutex);
        if (!failure) failure = std::current_exception();
        stop = true;
      }
      ready.notify_one();
    }
  };
  unsigned threads = o.threads ? o.threads : std::max(1u, std::thread::hardware_concurrency());
  threads = static_cast<unsigned>(
      std::min<std::size_t>(threads, std::max<std::size_t>(pending.size(), 1)));
  std::vector<std::thread> workers;
  for (unsigned t = 0; t < threads; ++t) workers.emplace_back(work);

  const auto start = std::chrono::steady_clock::now();
  auto last_draw = start - std::chrono::seconds(1);
  std::size_t done = size - pending.size();
  std::size_t received = 0;
  std::string write_error;
  {
    std::unique_lock lock(mutex);
    while (received < pending.size() && !failure) {
      ready.wait(lock, [&] { return !finished.empty() || failure; });
      while (!finished.empty()) {
        auto [index, record] = std::move(finished.front());
        finished.pop_front();
        ++received;
        ++done;
        if (journal && write_error.empty()) {
          const std::string line = fmt::format("{}\t{}\n", index, record);
          if (std::fwrite(line.data(), 1, line.size(), journal) != line.size() ||
              std::fflush(journal) != 0)
            write_error = std::strerror(errno);
        }
        records[index - range.first] = std::move(record);
      }
      const auto now = std::chrono::steady_clock::now();
      if (o.progress && (now - last_draw > std::chrono::milliseconds(200) || done == size)) {
        last_draw = now;
        draw_progress(*o.progress, o.unit_name, done, size,
                      std::chrono::duration<double>(now - start).count());
      }
    }
  }
  stop = true;
  for (auto& w : workers) w.join();
  if (o.progress) *o.progress << '\n';
  if (journal) std::fclose(journal);
  if (failure) std::rethrow_exception(failure);
  if (!write_error.empty()) throw InputError(o.journal, 0, 0, "cannot append: " + write_error);

  std::vector<std::string> out;
  out.reserve(size);
  for (auto& r : records) out.push_back(std::move(*r));
  return out;
}

std::string shard_file_text(const std::string& fingerprint, std::size_t count, Shard shard,
                            const std::vector<std::string>& records) {
  std::string text = header(fingerprint, count, shard);
  const UnitRange range = shard_range(count, shard);
  for (std::size_t i = 0; i < records.size(); ++i)
    text += fmt::format("{}\t{}\n", range.first + i, records[i]);
  return text;
}

std::vector<std::string> merge_shards(const std::vector<std::string>& files,
                                      const std::string& fingerprint, std::size_t count) {
  std::vector<std::optional<std::string>> records(count);
  std::vector<std::string> owner(count);
  for (const std::string& path : files) {
    const BatchFile file = read_batch_file(path, fingerprint, count, true);
    for (const auto& [index, record] : file.records) {
      if (records[index])
        throw InputError(path, 0, 0,
                         fmt::format("unit {} is also in {}: shards overlap", index, owner[index]));
      records[index] = record;
      owner[index] = path;
    }
  }
  std::vector<std::string> out;
  out.reserve(count);
  for (std::size_t i = 0; i < count; ++i) {
    if (!records[i])
      throw InputError(
          files.empty() ? std::string("merge") : files.front(), 0, 0,
          fmt::format("unit {} of {} is in no shard: a shard is missing or unfinished", i, count));
    out.push_back(std::move(*records[i]));
  }
  return out;
}

std::string format_numbers(const std::vector<double>& values) {
  std::string s;
  for (double v : values) s += (s.empty() ? "" : " ") + fmt::format("{}", v);
  return s;
}

std::vector<double> parse_numbers(const std::string& record) {
  std::vector<double> values;
  const char* p = record.data();
  const char* end = p + record.size();
  while (p < end) {
    double v = 0;
    const auto [next, ec] = std::from_chars(p, end, v);
    if (ec != std::errc()) throw std::invalid_argument("malformed record: " + record);
    values.push_back(v);
    p = next;
    while (p < end && *p == ' ') ++p;
  }
  return values;
}

void remove_journal(const std::string& journal) {
  if (journal.empty()) return;
  std::error_code ec;
  std::filesystem::remove(journal, ec);
}

}  // namespace courier
