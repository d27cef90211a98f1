#include "tools/experiments/batch.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <charconv>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <cstring>
#include <deque>
#include <exception>
#include <filesystem>
#include <fstream>
#include <memory>
#include <mutex>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <stop_token>
#include <thread>
#include <utility>

#include "sim/input_error.hpp"
#include "tools/io/json.hpp"
#include "tools/io/text_file.hpp"

namespace courier {
namespace {

constexpr const char* kMagic = "# courier batch v1";

// A fingerprint split back: the words before the first field (kind and
// format), then the fields in order, keys and values unescaped.
struct Fingerprint {
  std::string head;
  std::vector<std::pair<std::string, std::string>> fields;
  const std::string* find(const std::string& key) const {
    for (const auto& [k, v] : fields)
      if (k == key) return &v;
    return nullptr;
  }
};

std::string unescape(std::string_view text) {
  std::string s;
  for (std::size_t i = 0; i < text.size(); ++i) {
    unsigned value = 0;
    if (text[i] == '%' && i + 2 < text.size() &&
        std::from_chars(text.data() + i + 1, text.data() + i + 3, value, 16).ptr ==
            text.data() + i + 3) {
      s += static_cast<char>(value);
      i += 2;
    } else {
      s += text[i];
    }
  }
  return s;
}

Fingerprint split_fingerprint(const std::string& line) {
  Fingerprint f;
  std::istringstream words(line);
  for (std::string word; words >> word;) {
    const std::size_t equals = word.find('=');
    if (equals == std::string::npos && f.fields.empty())
      f.head += (f.head.empty() ? "" : " ") + word;
    else if (equals == std::string::npos)
      f.fields.emplace_back(unescape(word), "");
    else
      f.fields.emplace_back(unescape(word.substr(0, equals)), unescape(word.substr(equals + 1)));
  }
  return f;
}

// "the map file maps/room.map" for an input's key (role:path), else the key.
std::string input_name(const std::string& key) {
  const std::size_t colon = key.find(':');
  return colon == std::string::npos
             ? std::string()
             : "the " + key.substr(0, colon) + " file " + key.substr(colon + 1);
}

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
                     "written by another job: " + fingerprint_difference(job, fingerprint) +
                         (complete ? "; compute the shard again for this job"
                                   : "; remove the journal to start afresh"));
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

// A resumable journal: the header and the records an earlier run kept,
// rewritten whole, then one `index<TAB>record` line appended and flushed per
// finished unit. Closed when it goes (whatever ends the batch), so every
// line written is complete unless the process itself dies mid-write (and a
// rerun drops such a line). A default Journal writes nothing.
class Journal {
 public:
  Journal() = default;
  Journal(std::string path, const std::string& kept) : path_(std::move(path)) {
    write_file_atomically(path_, kept);  // drops an unfinished last line
    file_.reset(std::fopen(path_.c_str(), "ab"));
    if (!file_)
      throw InputError(path_, 0, 0, "cannot append: " + std::string(std::strerror(errno)));
  }

  // Appends one record. After a failed write nothing more is written and
  // check() throws: the batch goes on, the journal keeps what it has.
  void append(std::size_t index, const std::string& record) {
    if (!file_ || !error_.empty()) return;
    const std::string line = fmt::format("{}\t{}\n", index, record);
    if (std::fwrite(line.data(), 1, line.size(), file_.get()) != line.size() ||
        std::fflush(file_.get()) != 0)
      error_ = std::strerror(errno);
  }

  // Throws InputError if an append failed.
  void check() const {
    if (!error_.empty()) throw InputError(path_, 0, 0, "cannot append: " + error_);
  }

 private:
  struct Close {
    void operator()(std::FILE* f) const { std::fclose(f); }
  };
  std::string path_;
  std::unique_ptr<std::FILE, Close> file_;
  std::string error_;
};

// Worker threads running `unit` over `pending` (unit indices, taken in
// order), handing finished records to the caller through take(). The first
// exception a unit throws stops the others and is kept for failure(); a unit
// that throws something other than a std::exception fails as a
// std::runtime_error naming it. The threads are asked to stop and joined
// when the pool goes (std::jthread), so no exception, in a unit or in the
// caller, leaves one running; a unit in flight then still finishes.
class Workers {
 public:
  using Record = std::pair<std::size_t, std::string>;

  Workers(const std::vector<std::size_t>& pending,
          const std::function<std::string(std::size_t)>& unit, unsigned threads,
          std::string unit_name)
      : pending_(pending), unit_(unit), unit_name_(std::move(unit_name)) {
    threads_.reserve(threads);
    for (unsigned t = 0; t < threads; ++t)
      threads_.emplace_back([this](const std::stop_token& stop) { work(stop); });
  }
  Workers(const Workers&) = delete;
  Workers& operator=(const Workers&) = delete;
  ~Workers() { join(); }

  // Waits for finished records and moves them into `out`; false (with
  // nothing moved) once every unit has been handed over or one failed.
  bool take(std::deque<Record>& out) {
    std::unique_lock lock(mutex_);
    ready_.wait(lock, [&] { return !finished_.empty() || failure_ || handed_ == pending_.size(); });
    if (failure_ || finished_.empty()) return false;
    handed_ += finished_.size();
    out.insert(out.end(), std::make_move_iterator(finished_.begin()),
               std::make_move_iterator(finished_.end()));
    finished_.clear();
    return true;
  }

  // Stops the workers (a unit in flight finishes) and waits for them.
  void join() {
    for (std::jthread& t : threads_) t.request_stop();
    for (std::jthread& t : threads_)
      if (t.joinable()) t.join();
  }

  // After join(): the records finished but not taken yet.
  std::deque<Record> leftovers() {
    const std::lock_guard lock(mutex_);
    return std::move(finished_);
  }

  std::exception_ptr failure() {
    const std::lock_guard lock(mutex_);
    return failure_;
  }

 private:
  void work(const std::stop_token& stop) {
    for (;;) {
      if (stop.stop_requested() || failed_) return;
      const std::size_t k = next_.fetch_add(1);
      if (k >= pending_.size()) return;
      std::exception_ptr error;
      try {
        std::string record = unit_(pending_[k]);
        const std::lock_guard lock(mutex_);
        finished_.emplace_back(pending_[k], std::move(record));
      } catch (const std::exception&) {
        error = std::current_exception();
      } catch (...) {
        error = std::make_exception_ptr(std::runtime_error(
            fmt::format("{} {}: the unit threw something that is not a std::exception", unit_name_,
                        pending_[k])));
      }
      if (error) {
        const std::lock_guard lock(mutex_);
        if (!failure_) failure_ = error;
        failed_ = true;
      }
      ready_.notify_one();
    }
  }

  const std::vector<std::size_t>& pending_;
  const std::function<std::string(std::size_t)>& unit_;
  const std::string unit_name_;
  std::atomic<std::size_t> next_{0};
  std::atomic<bool> failed_{false};
  std::mutex mutex_;
  std::condition_variable ready_;
  std::deque<Record> finished_;  // under mutex_
  std::size_t handed_ = 0;       // records taken, under mutex_
  std::exception_ptr failure_;   // the first unit's exception, under mutex_
  // Last: destroyed (stopped and joined) before everything the threads use.
  std::vector<std::jthread> threads_;
};

}  // namespace

std::string fingerprint_field(std::string_view key, std::string_view value) {
  auto escape = [](std::string_view text) {
    std::string s;
    for (const char c : text) {
      const auto u = static_cast<unsigned char>(c);
      if (c == ' ' || c == '=' || c == '%' || u < 0x20 || u == 0x7f)
        s += fmt::format("%{:02X}", u);
      else
        s += c;
    }
    return s;
  };
  return escape(key) + "=" + escape(value);
}

std::string input_fields(const std::vector<ScenarioInput>& inputs) {
  std::string s;
  for (const ScenarioInput& i : inputs)
    s += " " + fingerprint_field(i.role + ":" + i.path, i.digest);
  return s;
}

std::string fingerprint_difference(const std::string& written, const std::string& current) {
  const Fingerprint was = split_fingerprint(written);
  const Fingerprint now = split_fingerprint(current);
  if (was.head != now.head)
    return fmt::format("its job is `{}`, this one `{}` (another command, or an older format)",
                       was.head, now.head);
  if (now.find("courier") != nullptr && was.find("courier") == nullptr)
    return "it was written by an older courier, whose fingerprint names neither the input files "
           "nor the version";
  std::vector<std::string> why;
  for (const auto& [key, value] : now.fields) {
    const std::string* old = was.find(key);
    const std::string input = input_name(key);
    if (old != nullptr && *old == value) continue;
    if (!input.empty())
      why.push_back(input +
                    (old != nullptr ? " has changed" : " is an input now, not in the file"));
    else
      why.push_back(
          fmt::format("{} {} in the file, {} now", key, old != nullptr ? *old : "absent", value));
  }
  for (const auto& [key, value] : was.fields) {
    if (now.find(key) != nullptr) continue;
    const std::string input = input_name(key);
    why.push_back(!input.empty() ? input + " was an input in the file, not now"
                                 : fmt::format("{} {} in the file, absent now", key, value));
  }
  if (why.empty())
    return fmt::format("the same fields in another order: `{}` in the file, `{}` now", written,
                       current);
  std::string s;
  for (const std::string& w : why) s += (s.empty() ? "" : "; ") + w;
  return s;
}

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
  Journal journal;
  if (!o.journal.empty()) journal = Journal(o.journal, kept);

  std::vector<std::size_t> pending;
  for (std::size_t i = 0; i < size; ++i)
    if (!records[i]) pending.push_back(range.first + i);

  unsigned threads = o.threads ? o.threads : std::max(1u, std::thread::hardware_concurrency());
  threads = static_cast<unsigned>(
      std::min<std::size_t>(threads, std::max<std::size_t>(pending.size(), 1)));
  const auto start = std::chrono::steady_clock::now();
  auto last_draw = start - std::chrono::seconds(1);
  std::size_t done = size - pending.size();
  auto keep = [&](std::deque<Workers::Record>& finished) {
    for (auto& [index, record] : finished) {
      journal.append(index, record);
      records[index - range.first] = std::move(record);
    }
    finished.clear();
  };
  std::exception_ptr failure;
  {
    Workers workers(pending, unit, threads, o.unit_name);
    for (std::deque<Workers::Record> finished; workers.take(finished);) {
      done += finished.size();
      keep(finished);
      const auto now = std::chrono::steady_clock::now();
      if (o.progress && (now - last_draw > std::chrono::milliseconds(200) || done == size)) {
        last_draw = now;
        draw_progress(*o.progress, o.unit_name, done, size,
                      std::chrono::duration<double>(now - start).count());
      }
    }
    workers.join();
    // Units in flight when one failed: journaled too, so a rerun redoes none.
    std::deque<Workers::Record> leftovers = workers.leftovers();
    keep(leftovers);
    failure = workers.failure();
  }
  if (o.progress) *o.progress << '\n';
  if (failure) std::rethrow_exception(failure);
  journal.check();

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
