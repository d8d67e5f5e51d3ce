#include "swarmsim/cosim/shm_transport.h"

#include <fcntl.h>
#include <linux/futex.h>
#include <pthread.h>
#include <sched.h>
#include <signal.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <limits>
#include <regex>
#include <stdexcept>
#include <unordered_map>
#include <vector>

#include "swarmsim/interface/channels.h"

namespace swarmsim::cosim {

namespace {

constexpr std::uint64_t kMagic = 0x53574D53484D3033ULL;  // "SWMSHM03"
constexpr int kMaxPatterns = 32;
constexpr std::size_t kPatternBytes = 192;
constexpr std::size_t kAlign = 16;
// A waiting reader spins while the bus carried a message within this long [ns]
// (see SpinForMessage).
constexpr std::int64_t kQuietNs = 20'000;
// A sched_yield that took longer than this [ns] ran another process: stop spinning.
constexpr std::int64_t kYieldTookOverNs = 5'000;

// One process's place in the segment. The owner writes its patterns before it
// first sleeps; publishers read them to decide whom to wake.
struct ReaderSlot {
  std::atomic<std::uint32_t> in_use;      // 0 free, 1 taken (claimed by compare-exchange)
  std::atomic<std::uint32_t> wake;        // futex word, bumped by publishers
  std::atomic<std::uint32_t> sleeping;    // kAwake, kAsleep (waits on `wake`) or kWoken
  std::atomic<std::uint32_t> sleep_base;  // `wake` when the owner went to sleep
  std::atomic<std::uint32_t> wake_after;  // wake the sleeper at `wake` - sleep_base >= this;
                                          // 0: at any message, data included (Poll)
  std::atomic<std::int32_t> cpu;          // the CPU the owner last ran on
  std::atomic<std::uint32_t> generation;  // bumped when the patterns change; odd while writing
  std::atomic<std::uint64_t> cursor;      // the owner has read every record before this offset
  std::uint32_t pattern_count;
  char patterns[kMaxPatterns][kPatternBytes];
};

// ReaderSlot::sleeping. A publisher that wakes a sleeper marks it kWoken first,
// so that no second publisher wakes it again and spinners on its CPU see that
// it is about to run (SpinForMessage).
constexpr std::uint32_t kAwake = 0, kAsleep = 1, kWoken = 2;

struct Header {
  std::atomic<std::uint64_t> magic;  // kMagic once the creator has set the segment up
  std::uint64_t ring_bytes;
  std::int32_t creator_pid;
  std::uint64_t creator_pid_namespace;   // inode of the creator's PID namespace (its pid means
                                         // nothing elsewhere)
  pthread_mutex_t write_lock;            // process-shared, robust
  std::atomic<std::uint64_t> reserved;   // end of the record being written (absolute offset)
  std::atomic<std::uint64_t> committed;  // end of the last complete record (absolute offset)
  std::atomic<std::uint64_t> spills;     // side segments created so far (names them)
  ReaderSlot slots[ShmTransport::kMaxReaders];
};

// Every record starts on a 16-byte boundary and never wraps around the ring end.
struct RecordHeader {
  std::uint32_t total;        // bytes including this header and padding
  std::uint32_t channel_len;  // 0 for a padding record
  std::uint32_t data_len;
  std::uint32_t kind;  // RecordKind
};
static_assert(sizeof(RecordHeader) == kAlign);

// RecordHeader::kind. A message larger than a quarter of the ring is spilled: its
// bytes go to a side segment of its own (SpillName), and its record in the ring
// carries a SpillRef instead of the data.
enum RecordKind : std::uint32_t { kMessage = 0, kPadding = 1, kSpilled = 2 };

// The data of a kSpilled record.
struct SpillRef {
  std::uint64_t serial;  // names the side segment (SpillName)
  std::uint64_t bytes;   // the message's size
};

// The side segment of spill `serial` of bus `name`: "<name>.<serial>".
std::string SpillName(const std::string& name, std::uint64_t serial) {
  return name + "." + std::to_string(serial);
}

// Inode of this process's PID namespace (0 if /proc does not say).
std::uint64_t PidNamespace() {
  struct stat st {};
  return ::stat("/proc/self/ns/pid", &st) == 0 ? static_cast<std::uint64_t>(st.st_ino) : 0;
}

std::size_t AlignUp(std::size_t n) { return (n + kAlign - 1) / kAlign * kAlign; }

std::string SegmentPath(const std::string& name) { return "/" + name; }

std::runtime_error SystemError(const std::string& what, const std::string& name) {
  return std::runtime_error(what + " shared-memory bus /dev/shm/" + name + ": " +
                            std::strerror(errno));
}

long Futex(std::atomic<std::uint32_t>* word, int op, std::uint32_t value, const timespec* timeout) {
  return ::syscall(SYS_futex, reinterpret_cast<std::uint32_t*>(word), op, value, timeout, nullptr,
                   0);
}

// True if one of the LCM channel patterns matches the whole name (LCM anchors its
// regular expressions).
bool MatchesAny(const std::vector<std::regex>& patterns, std::string_view channel) {
  return std::any_of(patterns.begin(), patterns.end(), [&](const std::regex& pattern) {
    return std::regex_match(channel.begin(), channel.end(), pattern);
  });
}

// The lockstep's control messages wake a sleeping reader. Data of step k (and
// METRICS) is committed to the ring before its publisher's READY k, hence
// before STEP k+1, so a reader waiting in PollFor finds it when STEP wakes it;
// waking it for each data message would cost a context switch each (measured:
// 4 x 10 KB per step went from 210 to 140-150 us per step without those wakes).
// Data wakes only a reader asleep in Poll: one that asked for a resend and
// waits for exactly that message.
bool IsControl(std::string_view channel) {
  for (const std::string_view control :
       {channels::kStep, channels::kReady, channels::kHello, channels::kResend}) {
    if (channel.size() > control.size() && channel.ends_with(control) &&
        channel[channel.size() - control.size() - 1] == '/') {
      return true;
    }
  }
  return false;
}

// Takes the ring's write lock. A writer holds it for one copy (microseconds),
// so a contending writer first retries for about as long before it sleeps in
// the kernel (a sleep and wake-up cost more than the wait). Returns what
// pthread_mutex_lock returns (EOWNERDEAD included).
int LockWriter(pthread_mutex_t* lock) {
  constexpr int kTries = 200;
  for (int i = 0; i < kTries; ++i) {
    const int result = pthread_mutex_trylock(lock);
    if (result != EBUSY) return result;
    __builtin_ia32_pause();
  }
  return pthread_mutex_lock(lock);
}

// A read-only mapping of a whole file, unmapped when it goes.
struct ReadMapping {
  void* base = MAP_FAILED;
  std::size_t bytes = 0;
  ReadMapping(int fd, std::size_t n)
      : base(::mmap(nullptr, n, PROT_READ, MAP_SHARED | MAP_POPULATE, fd, 0)), bytes(n) {}
  ReadMapping(const ReadMapping&) = delete;
  ReadMapping& operator=(const ReadMapping&) = delete;
  ~ReadMapping() {
    if (base != MAP_FAILED) ::munmap(base, bytes);
  }
};

// Unlinks every side segment of bus `name` that is left in /dev/shm.
void RemoveSpills(const std::string& name) {
  std::error_code error;
  for (const auto& entry : std::filesystem::directory_iterator("/dev/shm", error)) {
    const std::string file = entry.path().filename().string();
    if (file.starts_with(name + ".")) ::shm_unlink(SegmentPath(file).c_str());
  }
}

}  // namespace

struct ShmTransport::Impl {
  std::string name;
  bool owner = false;
  Header* header = nullptr;
  std::uint8_t* ring = nullptr;
  std::size_t mapped_bytes = 0;
  int slot_index = -1;
  std::uint64_t cursor = 0;
  std::uint64_t overruns = 0;
  Handler handler;
  std::vector<std::regex> subscriptions;
  std::unordered_map<std::string, bool> wanted;  // channel -> matches a subscription
  std::vector<std::uint8_t> scratch;
  // The side segments this process wrote that some reader may not have read yet.
  struct Spill {
    std::uint64_t serial;  // SpillName
    std::uint64_t end;     // end of its record in the ring (absolute offset)
  };
  std::vector<Spill> spills;

  // Publisher side: which slots want which channel, valid for the slot's generation.
  struct SlotMatch {
    std::uint32_t generation = 1;  // odd = never computed
    bool wants = true;
  };
  std::unordered_map<std::string, std::vector<SlotMatch>> slot_matches;
  std::vector<std::vector<std::regex>> foreign_patterns =
      std::vector<std::vector<std::regex>>(kMaxReaders);
  std::vector<std::uint32_t> foreign_generation = std::vector<std::uint32_t>(kMaxReaders, 1);

  ReaderSlot& slot() { return header->slots[slot_index]; }
  // Before sleeping in the kernel: yields the CPU in a loop while the bus is
  // active and the CPU otherwise idle, draining the ring. Returns the number
  // of messages dispatched meanwhile.
  int SpinForMessage(std::chrono::steady_clock::time_point deadline);
  // True if another process of the run is not asleep on `cpu` (works, spins or was woken).
  bool CpuWantedByOthers(int cpu) const;

  bool SlotWants(int k, const std::string& channel, std::vector<SlotMatch>& cache);
  // Wakes the sleeping readers subscribed to `channel` that wait for it: for a control
  // channel (IsControl) those whose count it completes, for a data channel those in Poll.
  void WakeSubscribers(std::string_view channel);
  // True if another process sleeps in Poll (waits for data).
  bool AnyDataWaiter() const;
  // Poll (`wake_after` 0: any message wakes) and PollFor (that many control messages).
  int Wait(std::chrono::microseconds timeout, std::uint32_t wake_after);
  // Dispatches every record committed since `cursor`; returns how many were dispatched.
  int Drain();
  // Appends one record under the write lock; returns the offset of its end.
  std::uint64_t Append(std::string_view channel, RecordKind kind,
                       std::span<const std::uint8_t> data);
  // Writes `data` to a new side segment; returns its reference for the ring.
  SpillRef WriteSpill(std::span<const std::uint8_t> data);
  // Hands the message of side segment `ref` to the handler; false if it is gone.
  bool DispatchSpill(const SpillRef& ref, std::string_view channel);
  // Removes the side segments of `spills` that every reader has read past.
  void RemoveReadSpills();
};

std::uint64_t ShmTransport::Impl::Append(std::string_view channel, RecordKind kind,
                                         std::span<const std::uint8_t> data) {
  Header& h = *header;
  const std::size_t need = AlignUp(sizeof(RecordHeader) + channel.size() + data.size());
  if (LockWriter(&h.write_lock) == EOWNERDEAD) {
    // A writer died holding the lock; its record was never committed.
    pthread_mutex_consistent(&h.write_lock);
  }
  std::uint64_t pos = h.committed.load(std::memory_order_relaxed);
  const std::uint64_t to_end = h.ring_bytes - pos % h.ring_bytes;
  const bool wrap = to_end < need;
  h.reserved.store(pos + (wrap ? to_end : 0) + need, std::memory_order_seq_cst);
  if (wrap) {
    const RecordHeader pad{static_cast<std::uint32_t>(to_end), 0, 0, kPadding};
    std::memcpy(ring + pos % h.ring_bytes, &pad, sizeof pad);
    pos += to_end;
  }
  std::uint8_t* at = ring + pos % h.ring_bytes;
  const RecordHeader rh{static_cast<std::uint32_t>(need),
                        static_cast<std::uint32_t>(channel.size()),
                        static_cast<std::uint32_t>(data.size()), kind};
  std::memcpy(at, &rh, sizeof rh);
  std::memcpy(at + sizeof rh, channel.data(), channel.size());
  if (!data.empty()) std::memcpy(at + sizeof rh + channel.size(), data.data(), data.size());
  h.committed.store(pos + need, std::memory_order_seq_cst);
  pthread_mutex_unlock(&h.write_lock);
  return pos + need;
}

SpillRef ShmTransport::Impl::WriteSpill(std::span<const std::uint8_t> data) {
  const SpillRef ref{header->spills.fetch_add(1, std::memory_order_relaxed), data.size()};
  const std::string path = SegmentPath(SpillName(name, ref.serial));
  const int fd = ::shm_open(path.c_str(), O_RDWR | O_CREAT | O_EXCL, 0600);
  if (fd < 0) throw SystemError("cannot create a side segment of the", name);
  for (std::size_t done = 0; done < data.size();) {
    const ssize_t n =
        ::pwrite(fd, data.data() + done, data.size() - done, static_cast<off_t>(done));
    if (n <= 0) {
      const std::runtime_error error = SystemError(
          "cannot write " + std::to_string(data.size()) + " bytes to a side segment of the", name);
      ::close(fd);
      ::shm_unlink(path.c_str());
      throw error;
    }
    done += static_cast<std::size_t>(n);
  }
  ::close(fd);
  return ref;
}

bool ShmTransport::Impl::DispatchSpill(const SpillRef& ref, std::string_view channel) {
  const int fd = ::shm_open(SegmentPath(SpillName(name, ref.serial)).c_str(), O_RDONLY, 0);
  if (fd < 0) return false;
  struct stat st {};
  const bool whole = ::fstat(fd, &st) == 0 && static_cast<std::uint64_t>(st.st_size) == ref.bytes;
  const ReadMapping mapping(fd, whole ? ref.bytes : 0);
  ::close(fd);
  if (!whole || mapping.base == MAP_FAILED) return false;
  handler(channel, std::span<const std::uint8_t>(static_cast<const std::uint8_t*>(mapping.base),
                                                 mapping.bytes));
  return true;
}

void ShmTransport::Impl::RemoveReadSpills() {
  if (spills.empty()) return;
  std::uint64_t read_by_all = std::numeric_limits<std::uint64_t>::max();
  for (const ReaderSlot& s : header->slots) {
    if (s.in_use.load(std::memory_order_acquire) != 0) {
      read_by_all = std::min(read_by_all, s.cursor.load(std::memory_order_acquire));
    }
  }
  std::erase_if(spills, [&](const Spill& spill) {
    if (spill.end > read_by_all) return false;
    ::shm_unlink(SegmentPath(SpillName(name, spill.serial)).c_str());
    return true;
  });
}

bool ShmTransport::Impl::SlotWants(int k, const std::string& channel,
                                   std::vector<SlotMatch>& cache) {
  ReaderSlot& s = header->slots[k];
  const std::uint32_t generation = s.generation.load(std::memory_order_acquire);
  if (generation % 2 == 1) return true;  // being written: wake to be safe
  SlotMatch& m = cache[k];
  if (m.generation == generation) return m.wants;
  if (foreign_generation[k] != generation) {
    std::vector<std::regex> patterns;
    const std::uint32_t count = std::min<std::uint32_t>(s.pattern_count, kMaxPatterns);
    for (std::uint32_t p = 0; p < count; ++p) {
      patterns.emplace_back(std::string(s.patterns[p], ::strnlen(s.patterns[p], kPatternBytes)));
    }
    if (s.generation.load(std::memory_order_acquire) != generation) return true;
    foreign_patterns[k] = std::move(patterns);
    foreign_generation[k] = generation;
  }
  const bool wants = MatchesAny(foreign_patterns[k], channel);
  m = {generation, wants};
  return wants;
}

bool ShmTransport::Impl::AnyDataWaiter() const {
  for (int k = 0; k < kMaxReaders; ++k) {
    const ReaderSlot& s = header->slots[k];
    if (k != slot_index && s.in_use.load(std::memory_order_acquire) != 0 &&
        s.sleeping.load(std::memory_order_seq_cst) == kAsleep &&
        s.wake_after.load(std::memory_order_seq_cst) == 0) {
      return true;
    }
  }
  return false;
}

void ShmTransport::Impl::WakeSubscribers(std::string_view channel) {
  const bool control = IsControl(channel);
  // Almost always nobody waits for data: skip the subscription lookup then.
  if (!control && !AnyDataWaiter()) return;
  const std::string full_name(channel);
  std::vector<SlotMatch>& cache = slot_matches.try_emplace(full_name, kMaxReaders).first->second;
  for (int k = 0; k < kMaxReaders; ++k) {
    ReaderSlot& s = header->slots[k];
    if (k == slot_index || s.in_use.load(std::memory_order_acquire) == 0) continue;
    if (!SlotWants(k, full_name, cache)) continue;
    // Data counts only for a sleeper in Poll: it would end a PollFor's count early.
    if (!control && s.wake_after.load(std::memory_order_seq_cst) != 0) continue;
    const std::uint32_t woken = s.wake.fetch_add(1, std::memory_order_seq_cst) + 1;
    std::uint32_t asleep = kAsleep;
    if (s.sleeping.load(std::memory_order_seq_cst) == kAsleep &&
        woken - s.sleep_base.load(std::memory_order_seq_cst) >=
            s.wake_after.load(std::memory_order_seq_cst) &&
        s.sleeping.compare_exchange_strong(asleep, kWoken, std::memory_order_seq_cst)) {
      Futex(&s.wake, FUTEX_WAKE, 1, nullptr);
    }
  }
}

// A sleep and its wake-up cost tens of microseconds on a VM (the sleeper's
// CPU halts, the waker sends it an interrupt), more than a short lockstep
// wait itself: the lockstep bench's step (4 x 10 KB) went from ~150 to ~75 us
// by spinning first. A spin only pays while this CPU has nothing else to do,
// though: next to a process that works (netsim, in the 100-UAV bench) it
// halved the run's speed, because sched_yield by a process that has run less
// than the others hands the CPU straight back to it. So the reader spins,
// yielding, while the bus is active (a message at most kQuietNs ago) and only
// while every other process of the run on its CPU sleeps (the slots say who
// is awake where; a spinner counts as awake, so one spinner per CPU is enough
// to keep it from halting); it also stops when a yield took long, i.e. some
// other program ran.
int ShmTransport::Impl::SpinForMessage(std::chrono::steady_clock::time_point deadline) {
  using std::chrono::steady_clock;
  ReaderSlot& own = slot();
  const int cpu = ::sched_getcpu();
  own.cpu.store(cpu, std::memory_order_relaxed);
  int dispatched = 0;
  auto now = steady_clock::now();
  auto quiet_until = now + std::chrono::nanoseconds(kQuietNs);
  while (now < quiet_until && now < deadline && !CpuWantedByOthers(cpu)) {
    if (header->committed.load(std::memory_order_acquire) != cursor) {
      if ((dispatched = Drain()) > 0) break;
      quiet_until = steady_clock::now() + std::chrono::nanoseconds(kQuietNs);  // others' traffic
    }
    const auto before = steady_clock::now();
    ::sched_yield();
    now = steady_clock::now();
    if (now - before > std::chrono::nanoseconds(kYieldTookOverNs)) break;
  }
  return dispatched;
}

bool ShmTransport::Impl::CpuWantedByOthers(int cpu) const {
  for (int k = 0; k < kMaxReaders; ++k) {
    const ReaderSlot& s = header->slots[k];
    if (k == slot_index || s.in_use.load(std::memory_order_relaxed) == 0) continue;
    if (s.cpu.load(std::memory_order_relaxed) == cpu &&
        s.sleeping.load(std::memory_order_acquire) != kAsleep) {
      return true;
    }
  }
  return false;
}

int ShmTransport::Impl::Drain() {
  const std::uint64_t ring_bytes = header->ring_bytes;
  int dispatched = 0;
  // A record read at `cursor` is intact if no writer had reserved past cursor + ring.
  const auto intact = [&] {
    return header->reserved.load(std::memory_order_acquire) <= cursor + ring_bytes;
  };
  const auto overrun = [&] {
    ++overruns;
    cursor = header->committed.load(std::memory_order_acquire);
  };
  while (true) {
    const std::uint64_t end = header->committed.load(std::memory_order_acquire);
    if (cursor == end) {
      slot().cursor.store(cursor, std::memory_order_release);  // for RemoveReadSpills
      return dispatched;
    }
    if (end - cursor > ring_bytes) {
      overrun();
      continue;
    }
    const std::uint8_t* at = ring + cursor % ring_bytes;
    RecordHeader rh;
    std::memcpy(&rh, at, sizeof rh);
    const bool sane = rh.total >= kAlign && rh.total % kAlign == 0 && rh.total <= end - cursor &&
                      sizeof rh + rh.channel_len + rh.data_len <= rh.total;
    if (!sane || !intact()) {
      overrun();
      continue;
    }
    if (rh.kind == kPadding) {
      cursor += rh.total;
      continue;
    }
    std::string channel(reinterpret_cast<const char*>(at + sizeof rh), rh.channel_len);
    if (!intact()) {
      overrun();
      continue;
    }
    auto [it, fresh] = wanted.try_emplace(channel, false);
    if (fresh) it->second = MatchesAny(subscriptions, channel);
    if (it->second && handler && rh.kind == kSpilled) {
      SpillRef ref{};
      std::memcpy(&ref, at + sizeof rh + rh.channel_len,
                  std::min<std::size_t>(sizeof ref, rh.data_len));
      if (rh.data_len != sizeof ref || !intact()) {
        overrun();
        continue;
      }
      cursor += rh.total;
      if (DispatchSpill(ref, channel)) {
        ++dispatched;
      } else {
        ++overruns;  // removed already: lost, as if the ring had overtaken this reader
      }
    } else if (it->second && handler) {
      scratch.assign(at + sizeof rh + rh.channel_len,
                     at + sizeof rh + rh.channel_len + rh.data_len);
      if (!intact()) {
        overrun();
        continue;
      }
      cursor += rh.total;
      handler(channel, scratch);
      ++dispatched;
    } else {
      cursor += rh.total;
    }
  }
}

ShmTransport::ShmTransport(const std::string& name, Role role, std::size_t ring_bytes)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.name = name;
  m.owner = role == Role::kCoordinator;
  const std::string path = SegmentPath(name);
  int fd = -1;
  if (m.owner) {
    ring_bytes = AlignUp(std::max<std::size_t>(ring_bytes, 1 << 16));
    fd = ::shm_open(path.c_str(), O_RDWR | O_CREAT | O_EXCL, 0600);
    if (fd < 0) throw SystemError("cannot create the", name);
    m.mapped_bytes = AlignUp(sizeof(Header)) + ring_bytes;
    if (::ftruncate(fd, static_cast<off_t>(m.mapped_bytes)) != 0) {
      ::close(fd);
      ::shm_unlink(path.c_str());
      throw SystemError("cannot size the", name);
    }
  } else {
    fd = ::shm_open(path.c_str(), O_RDWR, 0);
    if (fd < 0) throw SystemError("cannot open the", name);
    struct stat st {};
    if (::fstat(fd, &st) != 0 || static_cast<std::size_t>(st.st_size) <= sizeof(Header)) {
      ::close(fd);
      throw std::runtime_error("shared-memory bus /dev/shm/" + name + " is not a swarmsim bus");
    }
    m.mapped_bytes = static_cast<std::size_t>(st.st_size);
  }
  void* base =
      ::mmap(nullptr, m.mapped_bytes, PROT_READ | PROT_WRITE, MAP_SHARED | MAP_POPULATE, fd, 0);
  ::close(fd);
  if (base == MAP_FAILED) {
    if (m.owner) ::shm_unlink(path.c_str());
    throw SystemError("cannot map the", name);
  }
  m.header = static_cast<Header*>(base);
  m.ring = static_cast<std::uint8_t*>(base) + AlignUp(sizeof(Header));
  if (m.owner) {
    // A fresh tmpfs file is zero-filled: the atomics and slots start at 0.
    m.header->ring_bytes = ring_bytes;
    m.header->creator_pid = static_cast<std::int32_t>(::getpid());
    m.header->creator_pid_namespace = PidNamespace();
    pthread_mutexattr_t attr;
    pthread_mutexattr_init(&attr);
    pthread_mutexattr_setpshared(&attr, PTHREAD_PROCESS_SHARED);
    pthread_mutexattr_setrobust(&attr, PTHREAD_MUTEX_ROBUST);
    pthread_mutex_init(&m.header->write_lock, &attr);
    pthread_mutexattr_destroy(&attr);
    m.header->magic.store(kMagic, std::memory_order_release);
  } else if (m.header->magic.load(std::memory_order_acquire) != kMagic ||
             AlignUp(sizeof(Header)) + m.header->ring_bytes != m.mapped_bytes) {
    ::munmap(base, m.mapped_bytes);
    throw std::runtime_error("shared-memory bus /dev/shm/" + name +
                             " is not a swarmsim bus (or not ready)");
  }
  for (int k = 0; k < kMaxReaders && m.slot_index < 0; ++k) {
    std::uint32_t expected = 0;
    if (m.header->slots[k].in_use.compare_exchange_strong(expected, 1)) m.slot_index = k;
  }
  if (m.slot_index < 0) {
    ::munmap(base, m.mapped_bytes);
    throw std::runtime_error("shared-memory bus /dev/shm/" + name + " has no free reader slot (" +
                             std::to_string(kMaxReaders) + " processes)");
  }
  ReaderSlot& s = m.slot();
  s.generation.fetch_add(1);  // odd: writing
  s.pattern_count = 0;
  s.sleeping.store(kAwake);
  s.cpu.store(::sched_getcpu());
  s.generation.fetch_add(1);
  m.cursor = m.header->committed.load(std::memory_order_acquire);
  s.cursor.store(m.cursor, std::memory_order_release);
}

ShmTransport::~ShmTransport() {
  Impl& m = *impl_;
  m.slot().in_use.store(0, std::memory_order_release);
  m.RemoveReadSpills();  // the coordinator removes those still unread at the end
  ::munmap(m.header, m.mapped_bytes);
  if (m.owner) {
    ::shm_unlink(SegmentPath(m.name).c_str());
    RemoveSpills(m.name);
  }
}

void ShmTransport::Publish(std::string_view channel, std::span<const std::uint8_t> data) {
  Impl& m = *impl_;
  m.RemoveReadSpills();
  const std::size_t limit = m.header->ring_bytes / 4;
  if (AlignUp(sizeof(RecordHeader) + channel.size() + sizeof(SpillRef)) > limit) {
    throw std::runtime_error("channel name " + std::string(channel) +
                             " does not fit the shared-memory bus (ring " +
                             std::to_string(m.header->ring_bytes) + " bytes)");
  }
  if (AlignUp(sizeof(RecordHeader) + channel.size() + data.size()) <= limit) {
    m.Append(channel, kMessage, data);
  } else {
    const SpillRef ref = m.WriteSpill(data);
    const std::uint64_t end = m.Append(
        channel, kSpilled, std::span(reinterpret_cast<const std::uint8_t*>(&ref), sizeof ref));
    m.spills.push_back({ref.serial, end});
  }
  m.WakeSubscribers(channel);
}

void ShmTransport::SetHandler(Handler handler) { impl_->handler = std::move(handler); }

void ShmTransport::Subscribe(const std::string& channel) {
  Impl& m = *impl_;
  ReaderSlot& s = m.slot();
  if (s.pattern_count >= static_cast<std::uint32_t>(kMaxPatterns) ||
      channel.size() >= kPatternBytes) {
    throw std::runtime_error("shared-memory bus: too many or too long subscriptions (" + channel +
                             ")");
  }
  m.subscriptions.emplace_back(channel);
  m.wanted.clear();
  s.generation.fetch_add(1, std::memory_order_acq_rel);  // odd: publishers wake us meanwhile
  std::memcpy(s.patterns[s.pattern_count], channel.c_str(), channel.size() + 1);
  ++s.pattern_count;
  s.generation.fetch_add(1, std::memory_order_acq_rel);
}

int ShmTransport::Poll(std::chrono::microseconds timeout) { return impl_->Wait(timeout, 0); }

int ShmTransport::PollFor(std::chrono::microseconds timeout, int control_messages) {
  return impl_->Wait(timeout, static_cast<std::uint32_t>(std::max(control_messages, 1)));
}

int ShmTransport::Impl::Wait(std::chrono::microseconds timeout, std::uint32_t wake_after) {
  Impl& m = *this;
  ReaderSlot& s = m.slot();
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  s.wake_after.store(wake_after, std::memory_order_seq_cst);
  m.RemoveReadSpills();
  while (true) {
    if (const int n = m.Drain(); n > 0) return n;
    if (const int n = m.SpinForMessage(deadline); n > 0) return n;
    const std::uint32_t seen = s.wake.load(std::memory_order_seq_cst);
    s.sleep_base.store(seen, std::memory_order_seq_cst);
    s.sleeping.store(kAsleep, std::memory_order_seq_cst);
    if (m.header->committed.load(std::memory_order_seq_cst) != m.cursor) {
      s.sleeping.store(kAwake, std::memory_order_relaxed);
      continue;
    }
    const auto left = deadline - std::chrono::steady_clock::now();
    if (left <= std::chrono::nanoseconds::zero()) {
      s.sleeping.store(kAwake, std::memory_order_relaxed);
      return 0;
    }
    const auto ns = std::chrono::duration_cast<std::chrono::nanoseconds>(left).count();
    const timespec wait{static_cast<time_t>(ns / 1'000'000'000),
                        static_cast<long>(ns % 1'000'000'000)};
    Futex(&s.wake, FUTEX_WAIT, seen, &wait);
    s.cpu.store(::sched_getcpu(), std::memory_order_relaxed);
    s.sleeping.store(kAwake, std::memory_order_seq_cst);
  }
}

int ShmTransport::RemoveAbandoned() {
  int removed = 0;
  std::error_code error;
  for (const auto& entry : std::filesystem::directory_iterator("/dev/shm", error)) {
    const std::string name = entry.path().filename().string();
    if (!name.starts_with("swarmsim-") || name.find('.') != std::string::npos) continue;
    const int fd = ::shm_open(SegmentPath(name).c_str(), O_RDONLY, 0);
    if (fd < 0) continue;
    struct stat st {};
    pid_t creator = 0;
    if (::fstat(fd, &st) == 0 && static_cast<std::size_t>(st.st_size) >= sizeof(Header)) {
      void* base = ::mmap(nullptr, sizeof(Header), PROT_READ, MAP_SHARED, fd, 0);
      if (base != MAP_FAILED) {
        const Header* h = static_cast<const Header*>(base);
        if (h->magic.load(std::memory_order_acquire) == kMagic &&
            h->creator_pid_namespace == PidNamespace()) {
          creator = h->creator_pid;
        }
        ::munmap(base, sizeof(Header));
      }
    }
    ::close(fd);
    // A segment still being set up (no magic yet) or made in another PID namespace: left alone.
    if (creator > 0 && ::kill(creator, 0) != 0 && errno == ESRCH &&
        ::shm_unlink(SegmentPath(name).c_str()) == 0) {
      ++removed;
    }
  }
  // Side segments ("<bus>.<serial>") whose bus is gone.
  for (const auto& entry : std::filesystem::directory_iterator("/dev/shm", error)) {
    const std::string name = entry.path().filename().string();
    const std::size_t dot = name.find('.');
    if (!name.starts_with("swarmsim-") || dot == std::string::npos) continue;
    if (!std::filesystem::exists("/dev/shm/" + name.substr(0, dot), error) &&
        ::shm_unlink(SegmentPath(name).c_str()) == 0) {
      ++removed;
    }
  }
  return removed;
}

std::uint64_t ShmTransport::overrun_count() const { return impl_->overruns; }

}  // namespace swarmsim::cosim
