// The fuzz harness of issue 10 ("Fuzzed"): builds a TZbiorPunktowMaterialnych<double, 3> or
// <float, 2> from raw bytes and drives its public API (point_set.hpp, set_state.hpp) with a
// byte-coded sequence of calls, any float bit pattern and unchecked indices. libFuzzer links it
// with -fsanitize=fuzzer,address,undefined (set_fuzzer); replay_main.cpp links the same entry
// point into a plain program that replays files (set_fuzzer_replay, the ctests of the committed
// inputs). fuzz/README.md describes the input format and how to run it.
//
// The oracle, besides the sanitizers and libFuzzer's timeout (a stability query that never
// returns is a hang):
//  - a rejected call throws std::invalid_argument (any other exception is a finding) and leaves
//    the set as it was: the same SkrotStanu(), counts and Status();
//  - Status() is what set_state.hpp's TStatus promises: krokNieskonczony is the NumerKroku of the
//    first step (since ZerujStatus) after which a position or velocity was not finite, 0 while
//    there was none, and punktNieskonczony such a point; krokPonadGranica and punktPonadGranica
//    likewise for the speed bound of UstawGranicePredkosci. The harness sees the state after every
//    call, so it knows that step exactly; nothing but a step may make the state non-finite;
//  - Diagnoza().stanSkonczony is the finiteness of the state;
//  - a step advances NumerKroku by one and Czas by its dt (in T), keeps every pinned point on its
//    pin or path, and WykonajRuch is rejected unless a PrzygotujRuch prepared a motion that no
//    later change (a point, a spring, a force, a pin, a plane, an edit of the state) invalidated;
//  - a PrzygotujRuch that throws from inside (a path or a user force calling a mutator, which the
//    locked set rejects) leaves the state as it was and nothing prepared;
//  - a copy of the set steps to the same SkrotStanu() and Status() as the set, on any thread count;
//  - queries of a bad index are rejected, of a good one agree with the matrices;
//  - UstawNiejawnyEuler is accepted exactly for settings in range, which UstawieniaNiejawnegoEulera
//    then reports.
// A violation prints what broke and aborts.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <limits>
#include <map>
#include <optional>
#include <pointmass/pointmass.hpp>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace {

using pointmass::Algorytm;

// Bounds that keep one input to milliseconds.
constexpr std::size_t kMaxPoints = 64;
constexpr std::size_t kMaxSprings = 256;
constexpr std::size_t kMaxSteps = 64;
constexpr std::size_t kMaxStabilityQueries = 6;
constexpr std::size_t kMaxOps = 256;

bool Tracing() {
  static const bool trace = std::getenv("POINTMASS_FUZZ_TRACE") != nullptr;
  return trace;
}

#define FUZZ_TRACE(...)                  \
  do {                                   \
    if (Tracing()) {                     \
      std::fprintf(stderr, __VA_ARGS__); \
      std::fputc('\n', stderr);          \
    }                                    \
  } while (0)

/// A vector for the trace, each coordinate in hexadecimal floating point (exact).
template <typename V>
std::string Text(const V& v) {
  std::string text = "(";
  for (Eigen::Index d = 0; d < v.size(); ++d) {
    char number[32];
    std::snprintf(number, sizeof number, "%s%a", d ? ", " : "", double(v(d)));
    text += number;
  }
  return text + ")";
}

[[noreturn]] void Fail(std::size_t op, const char* what) {
  std::fprintf(stderr, "set_fuzzer: invariant violated at op %zu: %s\n", op, what);
  std::fflush(stderr);
  std::abort();
}

// ---- Rejected calls, with exceptions and without ----------------------------------------------

#if POINTMASS_HAS_EXCEPTIONS
/// Runs f; false when the library rejected it (std::invalid_argument). Other exceptions escape.
template <typename F>
bool Accepted(F&& f) {
  try {
    f();
    return true;
  } catch (const std::invalid_argument& e) {
    FUZZ_TRACE("  rejected: %s", e.what());
    return false;
  }
}
#else
bool g_rejected = false;
void NoteRejection(const char* message) {
  FUZZ_TRACE("  rejected: %s", message);
  g_rejected = true;
}
template <typename F>
bool Accepted(F&& f) {
  const bool outer = g_rejected;
  g_rejected = false;
  f();
  const bool accepted = !g_rejected;
  g_rejected = outer;
  return accepted;
}
#endif

// ---- The input: bytes, then zeros once they run out --------------------------------------------

class Input {
 public:
  Input(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
  bool Empty() const { return position_ >= size_; }
  std::uint8_t Byte() { return position_ < size_ ? data_[position_++] : 0; }
  template <typename U>
  U Raw() {
    unsigned char bytes[sizeof(U)];
    for (unsigned char& b : bytes) b = Byte();
    U u;
    std::memcpy(&u, bytes, sizeof u);
    return u;
  }

 private:
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t position_ = 0;
};

/// Values a physics engine meets or should survive, scaled to T's range.
template <typename T>
T Special(unsigned k) {
  using L = std::numeric_limits<T>;
  const int e = L::max_exponent;  // 1024 (double), 128 (float)
  const T table[] = {T(0),
                     -T(0),
                     T(1),
                     T(-1),
                     T(0.5),
                     T(2),
                     T(10),
                     T(-10),
                     T(100),
                     T(1000),
                     T(1e6),
                     T(1e-3),
                     T(1e-6),
                     T(1e-9),
                     T(0.1),
                     T(9.81),
                     T(-9.81),
                     T(1) / T(60),
                     T(1) / T(240),
                     T(1e-17),
                     T(0.3),
                     T(64),
                     L::max(),
                     -L::max(),
                     L::min(),
                     L::denorm_min(),
                     -L::denorm_min(),
                     L::infinity(),
                     -L::infinity(),
                     L::quiet_NaN(),
                     -L::quiet_NaN(),
                     L::signaling_NaN(),
                     L::epsilon(),
                     T(1) + L::epsilon(),
                     T(1) - L::epsilon() / T(2),
                     std::ldexp(T(1), e / 2),        // sqrt of the largest
                     std::ldexp(T(1), -e / 2),       // its inverse
                     std::ldexp(T(1), e - e / 16),   // huge (1e289 in double, 1e36 in float)
                     std::ldexp(T(1), -e + e / 16),  // tiny, still normal
                     std::ldexp(T(1), -e - 4),       // subnormal
                     std::ldexp(T(1), e / 4),
                     std::ldexp(T(1), -e / 4),
                     T(1e10),
                     T(-1e10),
                     T(0.999),
                     T(4),
                     T(3),
                     T(1e-12)};
  return table[k % (sizeof table / sizeof table[0])];
}

/// One T: a special value, a small multiple of 1/8, a mantissa at any scale, or raw bits.
template <typename T>
T Value(Input& in) {
  const std::uint8_t kind = in.Byte();
  if (kind < 96) return Special<T>(kind);
  if (kind < 160) return T(static_cast<std::int8_t>(in.Byte())) / T(8);
  if (kind < 208) {
    const int mantissa = static_cast<std::int8_t>(in.Byte());
    const int scale = std::numeric_limits<T>::max_exponent / 128;  // 8 (double), 1 (float)
    return std::ldexp(T(mantissa), int(static_cast<std::int8_t>(in.Byte())) * scale);
  }
  using Bits = std::conditional_t<sizeof(T) == 4, std::uint32_t, std::uint64_t>;
  const Bits bits = in.Raw<Bits>();
  T t;
  std::memcpy(&t, &bits, sizeof t);
  return t;
}

template <typename V>
V Vector(Input& in) {
  V v;
  for (Eigen::Index d = 0; d < v.size(); ++d) v(d) = Value<typename V::Scalar>(in);
  return v;
}

/// An index, unchecked: mostly near the set's size, sometimes far beyond.
std::size_t Index(Input& in, std::size_t size) {
  const std::uint8_t b = in.Byte();
  if (b < 0xE0) return b % (kMaxPoints + 8);
  switch (b & 7) {
    case 0: return size;
    case 1: return size - 1;  // SIZE_MAX on an empty set
    case 2: return std::numeric_limits<std::size_t>::max();
    case 3: return std::size_t(1) << 32;
    case 4: return std::size_t(1) << 63;
    case 5: return size + 1;
    default: return in.Raw<std::size_t>();
  }
}

/// An algorithm: mostly one of the library's, sometimes an enumerator value that names none.
Algorytm Algorithm(Input& in) {
  const std::uint8_t b = in.Byte();
  if (b < 0xF0) return pointmass::WszystkieAlgorytmy[b % pointmass::WszystkieAlgorytmy.size()];
  switch (b & 3) {
    case 0: return Algorytm(-1);
    case 1: return Algorytm(pointmass::WszystkieAlgorytmy.size());
    case 2: return Algorytm(std::numeric_limits<int>::max());
    default: return Algorytm(in.Raw<std::int32_t>());
  }
}

template <typename T>
bool Same(T a, T b) {  // bit for bit, every NaN alike
  return (std::isnan(a) && std::isnan(b)) || std::memcmp(&a, &b, sizeof a) == 0;
}

template <typename M>
bool AllFinite(const M& m) {
  for (Eigen::Index j = 0; j < m.cols(); ++j)
    for (Eigen::Index i = 0; i < m.rows(); ++i)
      if (!std::isfinite(m(i, j))) return false;
  return true;
}

template <typename M>
bool SameBits(const M& a, const M& b) {
  return a.rows() == b.rows() && a.cols() == b.cols() &&
         (a.size() == 0 ||
          std::memcmp(a.data(), b.data(), sizeof(typename M::Scalar) * std::size_t(a.size())) == 0);
}

bool SameStatus(const pointmass::TStatus& a, const pointmass::TStatus& b) {
  return a.krokNieskonczony == b.krokNieskonczony && a.punktNieskonczony == b.punktNieskonczony &&
         a.krokPonadGranica == b.krokPonadGranica && a.punktPonadGranica == b.punktPonadGranica &&
         a.krokNiezbiezny == b.krokNiezbiezny && a.iteracjeNiejawne == b.iteracjeNiejawne &&
         Same(a.residuumNiejawne, b.residuumNiejawne);
}

/// One of pointmass::WszystkieAlgorytmy.
bool Known(Algorytm alg) {
  for (Algorytm known : pointmass::WszystkieAlgorytmy)
    if (alg == known) return true;
  return false;
}

/// Whether the set has snapshots (ZapiszStan / PrzywrocStan, docs/snapshots.md): the snapshot
/// ops are compiled only then.
template <typename S, typename = void>
struct HasSnapshots : std::false_type {};
template <typename S>
struct HasSnapshots<
    S, std::void_t<decltype(std::declval<const S&>().ZapiszStan()),
                   decltype(std::declval<S&>().PrzywrocStan(std::vector<std::uint8_t>()))>>
    : std::true_type {};

/// 64-bit FNV-1a (the checksum of a snapshot's fields, docs/snapshots.md), written out again.
std::uint64_t Fnv1a(const std::uint8_t* data, std::size_t size) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (std::size_t i = 0; i < size; ++i) h = (h ^ data[i]) * 0x100000001b3ull;
  return h;
}

// ---- The run of one input on one configuration ------------------------------------------------

template <typename T, int D>
class Run {
 public:
  using Set = pointmass::TZbiorPunktowMaterialnych<T, D>;
  using Vec = typename Set::Wektor;
  using Mat = typename Set::Macierz;

  explicit Run(Input& in) : in_(in) {}

  void Go() {
    while (!in_.Empty() && op_ < kMaxOps) {
      ++op_;
      const auto start = std::chrono::steady_clock::now();
      Step();
      Check();
      FUZZ_TRACE("  (op %zu: %.3f ms)", op_,
                 std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                     .count());
    }
  }

 private:
  /// The set a step is running on, for the paths and user forces that call into it (a copy of
  /// the set carries copies of them, which must call into the copy).
  static Set*& Stepping() {
    static Set* set = nullptr;
    return set;
  }
  struct SteppingGuard {
    explicit SteppingGuard(Set& set) { Stepping() = &set; }
    ~SteppingGuard() { Stepping() = nullptr; }
    SteppingGuard(const SteppingGuard&) = delete;
    SteppingGuard& operator=(const SteppingGuard&) = delete;
  };
  /// Inside a step a callback's change of the set must be rejected. Counts the rejections, and
  /// (propagate) lets the exception out of the step, as a careless callback would.
  static void TryToChangeDuringStep(bool propagate) {
    Set* set = Stepping();
    if (!set) return;
#if POINTMASS_HAS_EXCEPTIONS
    try {
      set->DodajPunkt(T(1), Vec::Zero());
    } catch (const std::invalid_argument&) {
      ++InnerRejections();
      if (propagate) throw;
      return;
    }
#else
    (void)propagate;
    if (!Accepted([&] { set->DodajPunkt(T(1), Vec::Zero()); })) {
      ++InnerRejections();
      return;
    }
#endif
    Fail(0, "a callback changed the set during its step (DodajPunkt was not rejected)");
  }
  static std::size_t& InnerRejections() {
    static std::size_t count = 0;
    return count;
  }

  /// What a rejected call must leave as it was.
  struct Before {
    std::uint64_t hash;
    std::size_t points, springs, anchors;
    pointmass::TStatus status;
    bool finite;
  };
  Before Take() const {
    return {set_.SkrotStanu(),   set_.LiczbaPunktow(), set_.LiczbaSprezyn(),
            set_.LiczbaKotwic(), set_.Status(),        Finite()};
  }
  void Unchanged(const Before& b, const char* what) const {
    if (set_.SkrotStanu() != b.hash) Fail(op_, what);
    if (set_.LiczbaPunktow() != b.points || set_.LiczbaSprezyn() != b.springs ||
        set_.LiczbaKotwic() != b.anchors)
      Fail(op_, what);
    if (!SameStatus(set_.Status(), b.status)) Fail(op_, what);
  }
  /// After a call that is not a step: it cannot have made the state non-finite.
  void NotAStep(const Before& b, const char* what) const {
    if (b.finite && !Finite()) Fail(op_, what);
  }
  /// A call that either is rejected and changes nothing, or is accepted and is no step.
  template <typename F>
  bool Edit(const char* name, F&& f) {
    const Before b = Take();
    const bool ok = Accepted(f);
    FUZZ_TRACE("  %s: %s", name, ok ? "accepted" : "rejected");
    if (!ok) {
      Unchanged(b, name);
    } else {
      NotAStep(b, name);
    }
    return ok;
  }

  bool Finite() const { return AllFinite(set_.Polozenia()) && AllFinite(set_.Predkosci()); }
  void Changed() { prepared_ = Prepared::No; }

  // ---- Callbacks: pure functions of their arguments and of fuzzed constants ----

  typename Set::Sciezka Path() {
    const std::uint8_t kind = in_.Byte() % 5;
    const Vec a = Vector<Vec>(in_), b = Vector<Vec>(in_);
    FUZZ_TRACE("  path kind %d, a %s, b %s", int(kind), Text(a).c_str(), Text(b).c_str());
    switch (kind) {
      case 0: return [a](T) { return a; };
      case 1: return [a, b](T t) { return Vec(a + b * t); };
      case 2: {
        const T w = Value<T>(in_);
        return [a, b, w](T t) { return Vec(a + b * std::sin(w * t)); };
      }
      case 3: {
        const Vec c = Vector<Vec>(in_), d = Vector<Vec>(in_);
        return [a, b, c, d](T t) {
          using Bits = std::conditional_t<sizeof(T) == 4, std::uint32_t, std::uint64_t>;
          Bits bits;
          std::memcpy(&bits, &t, sizeof t);
          switch ((bits ^ (bits >> 7) ^ (bits >> 29)) & 3) {
            case 0: return a;
            case 1: return b;
            case 2: return c;
            default: return d;
          }
        };
      }
      default: {
        const bool propagate = in_.Byte() & 1;
        return [a, propagate](T) {
          TryToChangeDuringStep(propagate);
          return a;
        };
      }
    }
  }

  typename Set::SilaUzytkownika UserForce() {
    const std::uint8_t kind = in_.Byte() % 6;
    const Vec a = Vector<Vec>(in_);
    FUZZ_TRACE("  user force kind %d, a %s", int(kind), Text(a).c_str());
    switch (kind) {
      case 0: return [a](std::size_t, const Vec&, const Vec&, T) { return a; };
      case 1: {
        const T k = Value<T>(in_), c = Value<T>(in_);
        return [k, c](std::size_t, const Vec& r, const Vec& v, T) { return Vec(-k * r - c * v); };
      }
      case 2: {
        const Vec b = Vector<Vec>(in_);
        return
            [a, b](std::size_t i, const Vec&, const Vec&, T t) { return i % 2 ? a : Vec(b * t); };
      }
      case 3:  // reads the set it acts on, as a callback may
        return [a](std::size_t i, const Vec&, const Vec&, T) {
          Set* set = Stepping();
          if (!set || i >= set->LiczbaPunktow()) return a;
          const Vec r = set->Polozenie(i);
          (void)set->EnergiaKinetyczna();
          return Vec(a * T(set->LiczbaPunktow()) + r * T(0));
        };
      case 4: {
        const bool propagate = in_.Byte() & 1;
        return [a, propagate](std::size_t, const Vec&, const Vec&, T) {
          TryToChangeDuringStep(propagate);
          return a;
        };
      }
      default: return {};
    }
  }

  // ---- One call of the sequence ----

  void Step() {
    const std::uint8_t code = in_.Byte();
    switch (code % 35) {
      case 0: AddPoint(true); break;
      case 1: AddPoint(false); break;
      case 2: AddPoints(); break;
      case 3: AddSpring(false); break;
      case 4: AddSpring(true); break;
      case 5: {
        const Vec g = Vector<Vec>(in_);
        FUZZ_TRACE("op %zu UstawGrawitacje(%s)", op_, Text(g).c_str());
        if (Edit("UstawGrawitacje", [&] { set_.UstawGrawitacje(g); })) Changed();
        break;
      }
      case 6: {
        const T gamma = Value<T>(in_);
        FUZZ_TRACE("op %zu UstawOporLiniowy(%a)", op_, double(gamma));
        if (Edit("UstawOporLiniowy", [&] { set_.UstawOporLiniowy(gamma); })) Changed();
        break;
      }
      case 7: AddAnchor(); break;
      case 8: SetForce(); break;
      case 9: Grab(); break;
      case 10: MoveGrab(); break;
      case 11: {
        FUZZ_TRACE("op %zu PuscPunkt()", op_);
        const bool grabbed = set_.CzyChwycony();
        if (Edit("PuscPunkt", [&] { set_.PuscPunkt(); })) {
          if (set_.CzyChwycony()) Fail(op_, "PuscPunkt left a point grabbed");
          if (grabbed) {
            Changed();
          } else {
            prepared_ = std::min(prepared_, Prepared::Maybe);
          }
        }
        break;
      }
      case 12: ExternalForce(); break;
      case 13: Pin(false); break;
      case 14: Pin(true); break;
      case 15: Unpin(); break;
      case 16: AddCollider(); break;
      case 17: SetPointState(true); break;
      case 18: SetPointState(false); break;
      case 19: {
        const T vmax = in_.Byte() & 1 ? std::numeric_limits<T>::infinity() : Value<T>(in_);
        FUZZ_TRACE("op %zu UstawGranicePredkosci(%a)", op_, double(vmax));
        if (Edit("UstawGranicePredkosci", [&] { set_.UstawGranicePredkosci(vmax); })) {
          if (!Same(set_.GranicaPredkosci(), vmax)) Fail(op_, "GranicaPredkosci is not the bound");
          prepared_ = std::min(prepared_, Prepared::Maybe);
        }
        break;
      }
      case 20: Threads(); break;
      case 21: Prepare(); break;
      case 22: Commit(); break;
      case 23: StepMany(1); break;
      case 24: StepMany(1 + in_.Byte() % 8); break;
      case 25: {
        FUZZ_TRACE("op %zu ZerujStatus()", op_);
        if (Edit("ZerujStatus", [&] { set_.ZerujStatus(); })) {
          firstNonFinite_ = firstOverBound_ = 0;
          nonFiniteSeen_ = overBoundSeen_ = false;
          prepared_ = std::min(prepared_, Prepared::Maybe);
        }
        break;
      }
      case 26: {
        typename Set::SilaUzytkownika f = UserForce();
        FUZZ_TRACE("op %zu UstawSileUzytkownika", op_);
        if (Edit("UstawSileUzytkownika", [&] { set_.UstawSileUzytkownika(f); })) Changed();
        break;
      }
      case 27: Switches(); break;
      case 28: Queries(); break;
      case 29: Stability(); break;
      case 30: Forces(); break;
      case 31: CopyAndStep(); break;
      case 32: SaveStepRestore(); break;
      case 33: SaveCorruptRestore(); break;
      default: Topology(); break;
    }
  }

  void AddPoint(bool withVelocity) {
    const T m = Value<T>(in_);
    const Vec r = Vector<Vec>(in_);
    const Vec v = withVelocity ? Vector<Vec>(in_) : Vec::Zero();
    FUZZ_TRACE("op %zu DodajPunkt(%a, %s, %s)", op_, double(m), Text(r).c_str(), Text(v).c_str());
    if (set_.LiczbaPunktow() >= kMaxPoints) return;
    const std::size_t n = set_.LiczbaPunktow();
    std::size_t index = 0;
    const bool ok = Edit("DodajPunkt", [&] {
      index = withVelocity ? set_.DodajPunkt(m, r, v) : set_.DodajPunkt(m, r);
    });
    if (!ok) return;
    Changed();
    if (index != n || set_.LiczbaPunktow() != n + 1 || !SameBits(Mat(set_.Polozenie(n)), Mat(r)) ||
        !SameBits(Mat(set_.Predkosc(n)), Mat(v)) || !Same(set_.Masa(n), m))
      Fail(op_, "DodajPunkt did not add the point it was given");
  }

  void AddPoints() {
    const std::uint8_t b = in_.Byte();
    const Eigen::Index k = b % 4, extra = (b >> 2) % 4 == 3 ? 1 : 0;
    pointmass::TWiersz<T> m(k);
    Mat r(D, k + extra), v(D, k);
    for (Eigen::Index i = 0; i < k; ++i) m(i) = Value<T>(in_);
    for (Eigen::Index i = 0; i < k + extra; ++i) r.col(i) = Vector<Vec>(in_);
    for (Eigen::Index i = 0; i < k; ++i) v.col(i) = Vector<Vec>(in_);
    FUZZ_TRACE("op %zu DodajPunkty(%d points%s)", op_, int(k), extra ? ", one position more" : "");
    if (set_.LiczbaPunktow() + std::size_t(k) > kMaxPoints) return;
    const std::size_t n = set_.LiczbaPunktow();
    std::size_t first = 0;
    if (!Edit("DodajPunkty", [&] { first = set_.DodajPunkty(m, r, v); })) return;
    Changed();
    if (extra) Fail(op_, "DodajPunkty accepted more positions than masses");
    if (first != n || set_.LiczbaPunktow() != n + std::size_t(k))
      Fail(op_, "DodajPunkty did not add all its points");
  }

  void AddSpring(bool withLength) {
    const std::size_t a = Index(in_, set_.LiczbaPunktow()), b = Index(in_, set_.LiczbaPunktow());
    const T k = Value<T>(in_), c = Value<T>(in_);
    const T length = withLength ? Value<T>(in_) : T(0);
    FUZZ_TRACE("op %zu DodajSprezyne(%zu, %zu, %a, %a%s%a)", op_, a, b, double(k), double(c),
               withLength ? ", " : ", (distance) ", double(length));
    if (set_.LiczbaSprezyn() >= kMaxSprings) return;
    const std::size_t s = set_.LiczbaSprezyn();
    std::size_t index = 0;
    const bool ok = Edit("DodajSprezyne", [&] {
      index = withLength ? set_.DodajSprezyne(a, b, k, c, length) : set_.DodajSprezyne(a, b, k, c);
    });
    if (!ok) return;
    Changed();
    if (index != s || set_.LiczbaSprezyn() != s + 1)
      Fail(op_, "DodajSprezyne did not add one spring");
    const pointmass::TOpisSprezyny<T> opis = set_.Sprezyna(s);
    // By value, not by bits: springs share a material, so -0 may read +0.
    if (opis.a != a || opis.b != b || opis.material.sztywnosc != k ||
        opis.material.tlumienie != c || (withLength && opis.material.dlugoscSwobodna != length))
      Fail(op_, "Sprezyna does not describe the spring added");
  }

  void AddAnchor() {
    const std::size_t i = Index(in_, set_.LiczbaPunktow());
    const T k = Value<T>(in_);
    const Vec r0 = Vector<Vec>(in_);
    FUZZ_TRACE("op %zu DodajKotwice(%zu, %a, %s)", op_, i, double(k), Text(r0).c_str());
    const std::size_t before = set_.LiczbaKotwic();
    if (!Edit("DodajKotwice", [&] { set_.DodajKotwice(i, k, r0); })) return;
    Changed();
    if (set_.LiczbaKotwic() != before + 1) Fail(op_, "DodajKotwice did not add one anchor");
  }

  void SetForce() {
    const std::uint8_t kind = in_.Byte() % 6;
    FUZZ_TRACE("op %zu UstawSile(kind %d)", op_, int(kind));
    bool ok = false;
    switch (kind) {
      case 0: {
        const pointmass::TGrawitacja<T, D> g{Vector<Vec>(in_)};
        ok = Edit("UstawSile<TGrawitacja>", [&] { set_.UstawSile(g); });
        break;
      }
      case 1: {
        const pointmass::TOporLiniowy<T, D> drag{Value<T>(in_)};
        ok = Edit("UstawSile<TOporLiniowy>", [&] { set_.UstawSile(drag); });
        break;
      }
      case 2: {
        pointmass::TKotwice<T, D> anchors;
        const std::size_t count = in_.Byte() % 4;
        for (std::size_t j = 0; j < count; ++j) {
          const std::size_t i = Index(in_, set_.LiczbaPunktow());
          const T k = Value<T>(in_);
          anchors.kotwice.push_back({i, k, Vector<Vec>(in_)});
        }
        ok = Edit("UstawSile<TKotwice>", [&] { set_.UstawSile(anchors); });
        if (ok && set_.LiczbaKotwic() != count) Fail(op_, "UstawSile<TKotwice> lost anchors");
        break;
      }
      case 3: {
        pointmass::TChwyt<T, D> grab;
        if (in_.Byte() & 1) {
          pointmass::TOpisChwytu<T, D> opis;
          opis.indeks = Index(in_, set_.LiczbaPunktow());
          opis.cel = Vector<Vec>(in_);
          opis.predkoscCelu = Vector<Vec>(in_);
          opis.sztywnosc = Value<T>(in_);
          opis.tlumienie = Value<T>(in_);
          grab.opis = opis;
        }
        ok = Edit("UstawSile<TChwyt>", [&] { set_.UstawSile(grab); });
        if (ok && set_.CzyChwycony() != grab.opis.has_value())
          Fail(op_, "UstawSile<TChwyt> is not what CzyChwycony reports");
        break;
      }
      case 4: {
        pointmass::TWiatr<T, D> wind;
        wind.wspolczynnik = Value<T>(in_);
        wind.predkosc = Vector<Vec>(in_);
        const std::uint8_t field = in_.Byte() % 3;
        const Vec a = Vector<Vec>(in_);
        const T s = Value<T>(in_);
        if (field == 1) wind.pole = [a](const Vec&, T) { return a; };
        if (field == 2) wind.pole = [a, s](const Vec& r, T t) { return Vec(a * t + r * s); };
        ok = Edit("UstawSile<TWiatr>", [&] { set_.UstawSile(wind); });
        break;
      }
      default: {
        const pointmass::TSilaUzytkownika<T, D> user{UserForce()};
        ok = Edit("UstawSile<TSilaUzytkownika>", [&] { set_.UstawSile(user); });
        break;
      }
    }
    if (ok) Changed();
  }

  void Grab() {
    const std::size_t i = Index(in_, set_.LiczbaPunktow());
    const Vec target = Vector<Vec>(in_);
    const T k = Value<T>(in_), c = Value<T>(in_);
    FUZZ_TRACE("op %zu ChwycPunkt(%zu, %s, %a, %a)", op_, i, Text(target).c_str(), double(k),
               double(c));
    if (!Edit("ChwycPunkt", [&] { set_.ChwycPunkt(i, target, k, c); })) return;
    Changed();
    if (!set_.CzyChwycony() || set_.OpisChwytu()->indeks != i)
      Fail(op_, "ChwycPunkt grabbed no point or another one");
  }

  void MoveGrab() {
    const Vec target = Vector<Vec>(in_);
    const Vec speed = in_.Byte() & 1 ? Vector<Vec>(in_) : Vec::Zero();
    FUZZ_TRACE("op %zu PrzesunCelChwytu(%s, %s)", op_, Text(target).c_str(), Text(speed).c_str());
    const bool grabbed = set_.CzyChwycony();
    if (!Edit("PrzesunCelChwytu", [&] { set_.PrzesunCelChwytu(target, speed); })) return;
    Changed();
    if (!grabbed) Fail(op_, "PrzesunCelChwytu accepted without a grabbed point");
  }

  void ExternalForce() {
    const std::size_t i = Index(in_, set_.LiczbaPunktow());
    const Vec f = Vector<Vec>(in_);
    FUZZ_TRACE("op %zu DodajSileZewnetrzna(%zu, %s)", op_, i, Text(f).c_str());
    if (Edit("DodajSileZewnetrzna", [&] { set_.DodajSileZewnetrzna(i, f); })) Changed();
  }

  void Pin(bool withPath) {
    const std::size_t i = Index(in_, set_.LiczbaPunktow());
    typename Set::Sciezka path;
    if (withPath && in_.Byte() % 8 != 0) path = Path();  // sometimes an empty function
    FUZZ_TRACE("op %zu PrzypnijPunkt(%zu%s)", op_, i, withPath ? ", path" : "");
    const bool ok = Edit("PrzypnijPunkt", [&] {
      if (withPath) {
        set_.PrzypnijPunkt(i, path);
      } else {
        set_.PrzypnijPunkt(i);
      }
    });
    if (!ok) return;
    Changed();
    if (withPath && !path) Fail(op_, "PrzypnijPunkt accepted an empty path");
    pins_[i] = {Vec(set_.Polozenie(i)), path, true};
    if (withPath && !SameBits(Mat(path(set_.Czas())), Mat(set_.Polozenie(i))))
      Fail(op_, "PrzypnijPunkt with a path did not put the point on it");
  }

  void Unpin() {
    const std::size_t i = Index(in_, set_.LiczbaPunktow());
    FUZZ_TRACE("op %zu OdepnijPunkt(%zu)", op_, i);
    if (!Edit("OdepnijPunkt", [&] { set_.OdepnijPunkt(i); })) return;
    if (pins_.erase(i)) {
      Changed();
    } else {
      prepared_ = std::min(prepared_, Prepared::Maybe);
    }
  }

  /// A collider of any shape, static or moving, added or put in place of one; or a point's
  /// radius.
  void AddCollider() {
    const std::uint8_t b = in_.Byte();
    if ((b >> 6) & 1) {
      pointmass::TZderzeniaPunktow<T> z;
      z.wlaczone = b & 1;
      z.wCiele = (b >> 1) & 1;
      z.restytucja = Value<T>(in_);
      z.tarcie = Value<T>(in_);
      z.iteracje = in_.Byte() % 13;  // 0 is rejected
      const std::size_t i = Index(in_, set_.LiczbaPunktow());
      const std::uint32_t body = in_.Byte() % 3;
      FUZZ_TRACE("op %zu UstawZderzeniaPunktow(%d, %d, %a, %a, %zu); UstawCialo(%zu, %u)", op_,
                 int(z.wlaczone), int(z.wCiele), double(z.restytucja), double(z.tarcie), z.iteracje,
                 i, body);
      if (Edit("UstawZderzeniaPunktow", [&] { set_.UstawZderzeniaPunktow(z); })) Changed();
      if (Edit("UstawCialo", [&] { set_.UstawCialo(i, body); })) Changed();
      return;
    }
    if ((b >> 5) & 1) {
      const std::size_t i = Index(in_, set_.LiczbaPunktow());
      const T radius = Value<T>(in_);
      FUZZ_TRACE("op %zu UstawPromien(%zu, %a)", op_, i, double(radius));
      if (Edit("UstawPromien", [&] { set_.UstawPromien(i, radius); })) Changed();
      return;
    }
    pointmass::TZderzacz<T, D> collider;
    const Vec a = Vector<Vec>(in_), c = Vector<Vec>(in_);
    const T r = Value<T>(in_);
    switch (b & 3) {
      case 0: collider.ksztalt = pointmass::TPlaszczyzna<T, D>{a, c}; break;
      case 1: collider.ksztalt = pointmass::TKula<T, D>{a, r}; break;
      case 2: collider.ksztalt = pointmass::TKapsula<T, D>{a, c, r}; break;
      default: {
        pointmass::TProstopadloscian<T, D> box{a, c};
        // A rotation by an angle r in the first two axes (a reflection when bit 4 is set).
        box.obrot.setIdentity();
        box.obrot(0, 0) = box.obrot(1, 1) = std::cos(r);
        box.obrot(1, 0) = std::sin(r);
        box.obrot(0, 1) = ((b >> 4) & 1) ? std::sin(r) : -std::sin(r);
        collider.ksztalt = box;
      }
    }
    if ((b >> 2) & 1) collider.predkosc = Vector<Vec>(in_);
    collider.restytucja = Value<T>(in_);
    collider.tarcie = Value<T>(in_);
    const bool replace = (b >> 3) & 1;
    const std::size_t k = replace ? Index(in_, set_.Zderzacze().size()) : 0;
    FUZZ_TRACE("op %zu %s(%zu; shape %d, a %s, c %s, r %a, predkosc %s, restytucja %a, tarcie %a)",
               op_, replace ? "UstawZderzacz" : "DodajZderzacz", k, int(b & 3), Text(a).c_str(),
               Text(c).c_str(), double(r), Text(collider.predkosc).c_str(),
               double(collider.restytucja), double(collider.tarcie));
    const bool ok = replace ? Edit("UstawZderzacz", [&] { set_.UstawZderzacz(k, collider); })
                            : Edit("DodajZderzacz", [&] { set_.DodajZderzacz(collider); });
    if (ok) Changed();
  }

  /// Removes points or a spring, or sets the tearing limits: the index contracts hold.
  void Topology() {
    const std::uint8_t b = in_.Byte();
    if (b & 1) {
      pointmass::TRozrywanie<T> tearing;
      if (b & 2) tearing.wydluzenie = Value<T>(in_);
      if (b & 4) tearing.sila = Value<T>(in_);
      FUZZ_TRACE("op %zu UstawRozrywanie(%a, %a)", op_, double(tearing.wydluzenie),
                 double(tearing.sila));
      if (Edit("UstawRozrywanie", [&] { set_.UstawRozrywanie(tearing); })) Changed();
      return;
    }
    if (b & 2) {
      const std::size_t s = Index(in_, set_.LiczbaSprezyn());
      FUZZ_TRACE("op %zu UsunSprezyne(%zu)", op_, s);
      const std::size_t springs = set_.LiczbaSprezyn();
      const pointmass::TOpisSprezyny<T> next =
          s + 1 < springs ? set_.Sprezyna(s + 1) : pointmass::TOpisSprezyny<T>{};
      if (!Edit("UsunSprezyne", [&] { set_.UsunSprezyne(s); })) return;
      Changed();
      if (set_.LiczbaSprezyn() != springs - 1) Fail(op_, "UsunSprezyne did not remove one");
      if (s + 1 < springs && (set_.Sprezyna(s).a != next.a || set_.Sprezyna(s).b != next.b))
        Fail(op_, "UsunSprezyne did not move the next spring down");
      return;
    }
    std::vector<std::size_t> removed(1 + (b >> 2) % 3);
    for (std::size_t& i : removed) i = Index(in_, set_.LiczbaPunktow());
    FUZZ_TRACE("op %zu UsunPunkty(%zu indices, the first %zu)", op_, removed.size(), removed[0]);
    const std::size_t n = set_.LiczbaPunktow();
    std::vector<unsigned char> gone(n, 0);
    for (const std::size_t i : removed)
      if (i < n) gone[i] = 1;
    // Each spring that stays, its ends renumbered.
    std::vector<std::size_t> newIndex(n, 0);
    for (std::size_t i = 0, k = 0; i < n; ++i) newIndex[i] = gone[i] ? n : k++;
    std::vector<std::pair<std::size_t, std::size_t>> springs;
    for (std::size_t s = 0; s < set_.LiczbaSprezyn(); ++s) {
      const auto e = set_.Sprezyna(s);
      if (!gone[e.a] && !gone[e.b]) springs.emplace_back(newIndex[e.a], newIndex[e.b]);
    }
    if (!Edit("UsunPunkty", [&] { set_.UsunPunkty(removed); })) return;
    Changed();
    std::size_t left = 0;
    for (const unsigned char g : gone) left += !g;
    if (set_.LiczbaPunktow() != left || set_.LiczbaSprezyn() != springs.size())
      Fail(op_, "UsunPunkty did not remove the points and their springs");
    for (std::size_t s = 0; s < springs.size(); ++s)
      if (set_.Sprezyna(s).a != springs[s].first || set_.Sprezyna(s).b != springs[s].second)
        Fail(op_, "UsunPunkty did not renumber the springs that stay");
    for (const std::size_t i : set_.PunktyPrzypiete())
      if (i >= left) Fail(op_, "UsunPunkty left a pin past the points");
    // The model's pins, renumbered as the set's points: a removed point's pin goes with it.
    std::map<std::size_t, PinModel> pins;
    for (const auto& [i, pin] : pins_)
      if (i < n && !gone[i]) pins[newIndex[i]] = pin;
    pins_ = std::move(pins);
  }

  void SetPointState(bool position) {
    const std::size_t i = Index(in_, set_.LiczbaPunktow());
    const Vec value = Vector<Vec>(in_);
    FUZZ_TRACE("op %zu %s(%zu, %s)", op_, position ? "UstawPolozenie" : "UstawPredkosc", i,
               Text(value).c_str());
    const bool ok = Edit(position ? "UstawPolozenie" : "UstawPredkosc", [&] {
      if (position) {
        set_.UstawPolozenie(i, value);
      } else {
        set_.UstawPredkosc(i, value);
      }
    });
    const auto pin = pins_.find(i);
    if (i < set_.LiczbaPunktow() && pin != pins_.end()) {
      // A pinned point: its velocity is its pin's, a path sets its position, a fixed pin moves.
      if (!ok) return;
      Changed();
      if (!position || pin->second.path) Fail(op_, "a pinned point's velocity or path was set");
      pin->second.at = value;
      return;
    }
    if (!ok) return;
    Changed();
    const Vec now = position ? set_.Polozenie(i) : set_.Predkosc(i);
    if (!SameBits(Mat(now), Mat(value))) Fail(op_, "UstawPolozenie/UstawPredkosc did not set it");
  }

  void Threads() {
    const std::uint8_t b = in_.Byte();
    std::size_t count = 1 + b % 3;
    if (b >= 0xF8) count = b & 1 ? 0 : 65;
    FUZZ_TRACE("op %zu UstawLiczbeWatkow(%zu)", op_, count);
    if (!Edit("UstawLiczbeWatkow", [&] { set_.UstawLiczbeWatkow(count); })) {
      if (count >= 1 && count <= 64) Fail(op_, "UstawLiczbeWatkow rejected 1..3");
      return;
    }
    if (set_.LiczbaWatkow() != count) Fail(op_, "LiczbaWatkow is not what was set");
    prepared_ = std::min(prepared_, Prepared::Maybe);
  }

  void Switches() {
    const std::uint8_t b = in_.Byte();
    // 0xF0 and up: the implicit solve's settings; below, the three switches as before, so that
    // the committed inputs keep their meaning.
    if (b >= 0xF0) {
      ImplicitSettings();
    } else {
      FUZZ_TRACE("op %zu switch %d", op_, int(b % 3));
      switch (b % 3) {
        case 0: Edit("UlozSprezyny", [&] { set_.UlozSprezyny(); }); break;
        case 1:
          Edit("UstawPrzemiatanieReferencyjne",
               [&] { set_.UstawPrzemiatanieReferencyjne((b >> 2) & 1); });
          break;
        default:
          Edit("UstawZapisKontaktow", [&] { set_.UstawZapisKontaktow((b >> 2) & 1); });
          break;
      }
    }
    prepared_ = std::min(prepared_, Prepared::Maybe);
  }

  /// UstawNiejawnyEuler: accepted exactly when every setting is in its range, and then what the
  /// set reports; rejected, the settings stay. An accepted cap on the iterations is at most 64, so
  /// that an implicit step cannot take long; the range check sees 0 and 10^9 + 1.
  void ImplicitSettings() {
    pointmass::TUstawieniaNiejawnegoEulera<T> s;
    s.tolerancja = Value<T>(in_);
    const std::uint8_t cap = in_.Byte(), newton = in_.Byte(), multigrid = in_.Byte();
    s.iteracjeNajwyzej = cap >= 0xF0 ? (cap & 1 ? 0 : 1000000001) : std::size_t(1 + cap % 64);
    s.iteracjeNewtona = newton >= 0xF8 ? (newton & 1 ? 0 : 101) : std::size_t(1 + newton % 3);
    s.wielosiatkaOd = multigrid & 1 ? multigrid / 2 : std::numeric_limits<std::size_t>::max();
    FUZZ_TRACE("op %zu UstawNiejawnyEuler(%a, %zu, %zu, %zu)", op_, double(s.tolerancja),
               s.iteracjeNajwyzej, s.iteracjeNewtona, s.wielosiatkaOd);
    const pointmass::TUstawieniaNiejawnegoEulera<T> before = set_.UstawieniaNiejawnegoEulera();
    const bool ok = Edit("UstawNiejawnyEuler", [&] { set_.UstawNiejawnyEuler(s); });
    const bool valid = s.tolerancja > T(0) && s.tolerancja <= T(1) && s.iteracjeNajwyzej >= 1 &&
                       s.iteracjeNajwyzej <= 1000000000 && s.iteracjeNewtona >= 1 &&
                       s.iteracjeNewtona <= 100;
    if (ok != valid)
      Fail(op_, "UstawNiejawnyEuler accepted settings out of range, or not ones in it");
    const pointmass::TUstawieniaNiejawnegoEulera<T>& now = set_.UstawieniaNiejawnegoEulera();
    const pointmass::TUstawieniaNiejawnegoEulera<T>& expected = ok ? s : before;
    if (!Same(now.tolerancja, expected.tolerancja) ||
        now.iteracjeNajwyzej != expected.iteracjeNajwyzej ||
        now.iteracjeNewtona != expected.iteracjeNewtona ||
        now.wielosiatkaOd != expected.wielosiatkaOd)
      Fail(op_, "UstawieniaNiejawnegoEulera is not what UstawNiejawnyEuler left");
  }

  // ---- Stepping ----

  /// State that a PrzygotujRuch thrown out of (from a callback) must leave as it was.
  struct Kept {
    Mat r, v;
    T time;
    std::size_t step;
  };
  Kept Keep() const { return {set_.Polozenia(), set_.Predkosci(), set_.Czas(), set_.NumerKroku()}; }
  void SameAsKept(const Kept& k, const char* what) const {
    if (!SameBits(k.r, set_.Polozenia()) || !SameBits(k.v, set_.Predkosci()) ||
        !Same(k.time, set_.Czas()) || k.step != set_.NumerKroku())
      Fail(op_, what);
  }

  /// PrzygotujRuch (commit false) or Krok (commit true) of dt, alg on the set, with the oracle.
  bool StepOnce(T dt, Algorytm alg, bool commit) {
    FUZZ_TRACE("op %zu %s(%a, %d)", op_, commit ? "Krok" : "PrzygotujRuch", double(dt), int(alg));
    const Before b = Take();
    const Kept kept = Keep();
    const std::size_t inner = InnerRejections();
    const T bound = set_.GranicaPredkosci();
    bool ok;
    {
      const SteppingGuard guard(set_);
      ok = Accepted([&] {
        if (commit) {
          set_.Krok(dt, alg);
        } else {
          set_.PrzygotujRuch(dt, alg);
        }
      });
    }
    // A valid dt is finite, positive, and keeps Czas() finite.
    const bool validDt = std::isfinite(dt) && dt > T(0) && std::isfinite(kept.time + dt);
    const bool validAlg = Known(alg);
    if (!ok) {
      if (InnerRejections() == inner) {
        if (validDt && validAlg) Fail(op_, "a step of a valid dt and algorithm was rejected");
        Unchanged(b, "a rejected step changed the set");
      } else {
        // Thrown out of by a callback: the state as it was, nothing prepared.
        SameAsKept(kept, "a step thrown out of changed the state");
        if (!SameStatus(set_.Status(), b.status)) Fail(op_, "a step thrown out of set Status");
        prepared_ = Prepared::No;
      }
      return false;
    }
    if (!validDt || !validAlg) Fail(op_, "a step of a bad dt or algorithm was accepted");
    if (commit) {
      Committed(dt, bound, b.springs);
    } else {
      SameAsKept(kept, "PrzygotujRuch changed the current state");
      prepared_ = Prepared::Yes;
      preparedDt_ = dt;
      preparedBound_ = bound;
    }
    return true;
  }

  void Prepare() {
    const T dt = Value<T>(in_);
    const Algorytm alg = Algorithm(in_);
    if (steps_ >= kMaxSteps) return;
    ++steps_;
    StepOnce(dt, alg, false);
  }

  void Commit() {
    FUZZ_TRACE("op %zu WykonajRuch()", op_);
    const Before b = Take();
    bool ok;
    {
      const SteppingGuard guard(set_);
      ok = Accepted([&] { set_.WykonajRuch(); });
    }
    if (!ok) {
      if (prepared_ == Prepared::Yes) Fail(op_, "WykonajRuch rejected a prepared motion");
      Unchanged(b, "a rejected WykonajRuch changed the set");
      return;
    }
    if (prepared_ == Prepared::No) Fail(op_, "WykonajRuch committed a motion it should not have");
    Committed(preparedDt_, preparedBound_, b.springs);
  }

  void StepMany(int count) {
    const T dt = Value<T>(in_);
    const Algorytm alg = Algorithm(in_);
    for (int i = 0; i < count && steps_ < kMaxSteps; ++i) {
      ++steps_;
      if (!StepOnce(dt, alg, true)) break;
      Check();
    }
  }

  /// The oracle of a committed step of dt, checked against the speed bound in force then.
  void Committed(T dt, T bound, std::size_t springsBefore) {
    prepared_ = Prepared::No;
    if (set_.LiczbaSprezyn() + set_.Zerwane().size() != springsBefore)
      Fail(op_, "the springs that broke are not the springs removed");
    for (std::size_t k = 0; k < set_.Zerwane().size(); ++k)
      if (set_.Zerwane()[k].indeks >= springsBefore ||
          (k > 0 && set_.Zerwane()[k].indeks <= set_.Zerwane()[k - 1].indeks))
        Fail(op_, "Zerwane() does not list old spring indices in increasing order");
    ++committed_;
    time_ += dt;
    if (set_.NumerKroku() != committed_) Fail(op_, "NumerKroku is not the number of steps");
    if (!Same(set_.Czas(), time_)) Fail(op_, "Czas is not the sum of the steps");
    const pointmass::TStatus& status = set_.Status();
    const std::size_t n = set_.LiczbaPunktow();
    FUZZ_TRACE("  step %zu committed: finite %d, max |v| %a, Status (%zu, %zu, %zu, %zu)",
               committed_, int(Finite()),
               n ? double(set_.Predkosci().colwise().norm().maxCoeff()) : 0.0,
               status.krokNieskonczony, status.punktNieskonczony, status.krokPonadGranica,
               status.punktPonadGranica);
    if (!Finite()) nonFiniteSeen_ = true;
    if (firstNonFinite_ == 0 && !Finite()) {
      firstNonFinite_ = committed_;
      const std::size_t p = status.punktNieskonczony;
      if (status.krokNieskonczony == committed_ &&
          (p >= n || (AllFinite(set_.Polozenia().col(Eigen::Index(p))) &&
                      AllFinite(set_.Predkosci().col(Eigen::Index(p))))))
        Fail(op_, "Status().punktNieskonczony names a finite point");
    }
    if (firstOverBound_ == 0 && bound != std::numeric_limits<T>::infinity()) {
      const T v2 = bound * bound;
      for (std::size_t i = 0; i < n; ++i)
        if (set_.Predkosci().col(Eigen::Index(i)).squaredNorm() > v2) {
          firstOverBound_ = committed_;
          overBoundSeen_ = true;
          break;
        }
      const std::size_t p = status.punktPonadGranica;
      if (firstOverBound_ == committed_ && status.krokPonadGranica == committed_ &&
          (p >= n || !(set_.Predkosci().col(Eigen::Index(p)).squaredNorm() > v2)))
        Fail(op_, "Status().punktPonadGranica names a point within the bound");
    }
    for (const auto& [i, pin] : pins_) {
      if (!pin.known) continue;
      const Vec expected = pin.path ? pin.path(set_.Czas()) : pin.at;
      if (!SameBits(Mat(expected), Mat(set_.Polozenie(i))))
        Fail(op_, "a pinned point left its pin or path");
    }
  }

  /// Cheap checks after every call.
  void Check() const {
    const pointmass::TStatus& status = set_.Status();
    if (status.krokNieskonczony != firstNonFinite_) {
      std::fprintf(stderr, "Status().krokNieskonczony = %zu, first non-finite step seen = %zu\n",
                   status.krokNieskonczony, firstNonFinite_);
      Fail(op_, "Status().krokNieskonczony is not the first step that left a non-finite state");
    }
    if (status.krokPonadGranica != firstOverBound_) {
      std::fprintf(stderr, "Status().krokPonadGranica = %zu, first step over the bound = %zu\n",
                   status.krokPonadGranica, firstOverBound_);
      Fail(op_, "Status().krokPonadGranica is not the first step that passed the speed bound");
    }
    // Independent of the model's step numbers (a restored counter may wrap): once a step left a
    // non-finite state, or one over the bound, Status must not say there was none.
    if (nonFiniteSeen_ && status.krokNieskonczony == 0)
      Fail(op_, "a step left a non-finite state and Status().krokNieskonczony is 0");
    if (overBoundSeen_ && status.krokPonadGranica == 0)
      Fail(op_, "a step passed the speed bound and Status().krokPonadGranica is 0");
    if (set_.NumerKroku() != committed_ || !Same(set_.Czas(), time_))
      Fail(op_, "NumerKroku or Czas changed without a step");
    std::vector<std::size_t> pinned = set_.PunktyPrzypiete();
    std::sort(pinned.begin(), pinned.end());
    if (pinned.size() != pins_.size() ||
        !std::equal(pinned.begin(), pinned.end(), pins_.begin(),
                    [](std::size_t i, const auto& pin) { return i == pin.first; }))
      Fail(op_, "PunktyPrzypiete are not the points pinned");
  }

  // ---- Queries ----

  void Queries() {
    const std::uint8_t b = in_.Byte();
    const std::size_t i = Index(in_, set_.LiczbaPunktow());
    FUZZ_TRACE("op %zu queries %d (%zu)", op_, int(b % 6), i);
    const Before before = Take();
    const std::size_t n = set_.LiczbaPunktow();
    switch (b % 6) {
      case 0:
        (void)set_.EnergiaKinetyczna();
        (void)set_.EnergiaPotencjalnaSprezyn();
        (void)set_.EnergiaPotencjalnaGrawitacji();
        (void)set_.EnergiaPotencjalnaKotwic();
        (void)set_.EnergiaPotencjalnaChwytu();
        (void)set_.EnergiaPotencjalna();
        (void)set_.EnergiaCalkowita();
        (void)set_.Ped();
        (void)set_.MomentPedu();
        (void)set_.SrodekMasy();
        (void)set_.PracaSilZewnetrznychKroku();
        break;
      case 1: {
        Vec r, v;
        T m = T(0);
        const bool ok = Accepted([&] {
          r = set_.Polozenie(i);
          v = set_.Predkosc(i);
          m = set_.Masa(i);
        });
        if (ok != (i < n))
          Fail(op_, "Polozenie/Predkosc/Masa: a bad index accepted or a good one not");
        if (ok && (!SameBits(Mat(r), Mat(set_.Polozenia().col(Eigen::Index(i)))) ||
                   !SameBits(Mat(v), Mat(set_.Predkosci().col(Eigen::Index(i)))) ||
                   !Same(m, set_.Masy()(Eigen::Index(i)))))
          Fail(op_, "Polozenie/Predkosc/Masa disagree with the matrices");
        break;
      }
      case 2: {
        pointmass::TOpisSprezyny<T> opis;
        const bool ok = Accepted([&] {
          opis = set_.Sprezyna(i);
          (void)set_.DlugoscSprezyny(i);
        });
        if (ok != (i < set_.LiczbaSprezyn()))
          Fail(op_, "Sprezyna/DlugoscSprezyny: a bad index accepted or a good one not");
        if (ok && (opis.a >= n || opis.b >= n || opis.a == opis.b))
          Fail(op_, "Sprezyna names ends that are not two points of the set");
        break;
      }
      case 3: {
        const bool ok = Accepted([&] { (void)set_.OpisKotwicy(i); });
        if (ok != (i < set_.LiczbaKotwic()))
          Fail(op_, "OpisKotwicy: a bad index accepted or a good one not");
        break;
      }
      case 4: {
        const pointmass::TUkladSprezyn layout = set_.UkladSprezyn();
        if (layout.sprezynyWPasmach + layout.sprezynyPozostale != set_.LiczbaSprezyn())
          Fail(op_, "UkladSprezyn does not account for every spring");
        break;
      }
      default: {
        if (set_.SkrotStanu() != set_.SkrotStanu()) Fail(op_, "SkrotStanu is not a function");
        if (set_.LiczbaKontaktow() > n) Fail(op_, "LiczbaKontaktow exceeds the points");
        for (const pointmass::TKontakt<T, D>& k : set_.Kontakty())
          if (k.punkt >= n ||
              (k.innyPunkt == k.kZadnego ? k.zderzacz >= set_.Zderzacze().size()
                                         : k.innyPunkt >= n || k.zderzacz != k.kZadnego) ||
              !(std::abs(k.normalna.norm() - T(1)) < T(1e-3)) || !(k.glebokosc >= T(0)))
            Fail(op_, "a contact names no point or collider, or has no unit normal or depth");
        const T free = set_.MaksymalnyStabilnyKrokBezTlumienia();
        FUZZ_TRACE("  MaksymalnyStabilnyKrokBezTlumienia = %a", double(free));
        if (std::isnan(free) || free < T(0))
          Fail(op_, "MaksymalnyStabilnyKrokBezTlumienia is NaN or negative");
        break;
      }
    }
    Unchanged(before, "a const query changed the set");
  }

  void Stability() {
    const std::uint8_t b = in_.Byte();
    const Algorytm alg = Algorithm(in_);
    FUZZ_TRACE("op %zu stability %d (algorithm %d)", op_, int(b % 3), int(alg));
    if (stabilityQueries_ >= kMaxStabilityQueries) return;
    ++stabilityQueries_;
    const Before before = Take();
    const bool validAlg = Known(alg);
    switch (b % 3) {
      case 0: {
        const pointmass::TDiagnoza d = set_.Diagnoza();
        if (d.stanSkonczony != Finite()) Fail(op_, "Diagnoza().stanSkonczony is wrong");
        break;
      }
      case 1: {
        T krok = T(0), omegaMax = T(0);
        const bool ok = Accepted([&] {
          const pointmass::TGranicaStabilnosci<T> g = set_.GranicaStabilnosci(alg);
          krok = g.krok;
          omegaMax = g.omegaMax;
        });
        if (ok != validAlg)
          Fail(op_, "GranicaStabilnosci: a bad algorithm accepted or a good one not");
        FUZZ_TRACE("  krok %a omegaMax %a", double(krok), double(omegaMax));
        if (ok && Finite() && (std::isnan(krok) || krok < T(0)))
          Fail(op_, "GranicaStabilnosci().krok is NaN or negative on a finite state");
        break;
      }
      default: {
        T krok = T(0);
        const bool ok = Accepted([&] { krok = set_.MaksymalnyStabilnyKrok(alg); });
        if (ok != validAlg)
          Fail(op_, "MaksymalnyStabilnyKrok: a bad algorithm accepted or a good one not");
        if (ok && Finite() && (std::isnan(krok) || krok < T(0)))
          Fail(op_, "MaksymalnyStabilnyKrok is NaN or negative on a finite state");
        break;
      }
    }
    Unchanged(before, "a stability query changed the set");
  }

  void Forces() {
    const std::uint8_t b = in_.Byte();
    const std::size_t n = set_.LiczbaPunktow();
    const Eigen::Index cr = Eigen::Index(b & 1 ? n + 1 : n), cv = Eigen::Index(b & 2 ? n + 2 : n);
    Mat r = Mat::Zero(D, cr), v = Mat::Zero(D, cv);
    r.leftCols(std::min(cr, Eigen::Index(n))) = set_.Polozenia();
    v.leftCols(std::min(cv, Eigen::Index(n))) = set_.Predkosci();
    if (n > 0) r.col(Eigen::Index(in_.Byte() % n)) = Vector<Vec>(in_);
    const T t = Value<T>(in_);
    FUZZ_TRACE("op %zu ObliczSily(%ld, %ld columns, t %a)", op_, long(cr), long(cv), double(t));
    const Before before = Take();
    Mat f;
    const bool ok = Accepted([&] { set_.ObliczSily(r, v, t, f); });
    if (ok != (cr == Eigen::Index(n) && cv == Eigen::Index(n)))
      Fail(op_, "ObliczSily: wrong sizes accepted or right ones rejected");
    if (ok && (f.rows() != D || f.cols() != Eigen::Index(n)))
      Fail(op_, "ObliczSily: the force has the wrong size");
    Unchanged(before, "ObliczSily changed the set");
  }

  /// A copy (on another thread count) steps as the set does, bit for bit.
  void CopyAndStep() {
    const std::uint8_t b = in_.Byte();
    const T dt = Value<T>(in_);
    const Algorytm alg = Algorithm(in_);
    FUZZ_TRACE("op %zu copy and step (%d)", op_, int(b));
    if (steps_ >= kMaxSteps) return;
    Set copy = set_;
    if (b & 1) {
      Set assigned;
      assigned = set_;
      copy = std::move(assigned);
    }
    if (copy.SkrotStanu() != set_.SkrotStanu() || !SameStatus(copy.Status(), set_.Status()))
      Fail(op_, "a copy differs from its set");
    copy.UstawLiczbeWatkow(1 + (b >> 1) % 3);
    const std::size_t count = 1 + (b >> 3) % 4;
    for (std::size_t k = 0; k < count && steps_ < kMaxSteps; ++k) {
      ++steps_;
      const bool ok = StepOnce(dt, alg, true);
      bool copyOk;
      {
        const SteppingGuard guard(copy);
        copyOk = Accepted([&] { copy.Krok(dt, alg); });
      }
      if (ok != copyOk) Fail(op_, "a copy accepted a step its set rejected, or the reverse");
      if (copy.SkrotStanu() != set_.SkrotStanu() || !SameStatus(copy.Status(), set_.Status()))
        Fail(op_, "a copy stepped to another state than its set");
      if (!ok) break;
      Check();
    }
  }

  // ---- Snapshots (docs/snapshots.md) ----

  /// Save, step, restore: the state before; stepping again gives the same bits at every step.
  void SaveStepRestore() {
    const std::uint8_t b = in_.Byte();
    const T dt = Value<T>(in_);
    const Algorytm alg = Algorithm(in_);
    FUZZ_TRACE("op %zu save, step, restore (%d)", op_, int(b));
    if constexpr (HasSnapshots<Set>::value) {
      const std::vector<std::uint8_t> saved = set_.ZapiszStan();
      if (set_.ZapiszStan() != saved) Fail(op_, "ZapiszStan twice gave two buffers");
      const Before before = Take();
      const Model model = SaveModel();
      const std::size_t count = b % 5;
      std::vector<std::uint64_t> hashes;
      for (std::size_t k = 0; k < count && steps_ < kMaxSteps; ++k) {
        ++steps_;
        if (!StepOnce(dt, alg, true)) break;
        Check();
        hashes.push_back(set_.SkrotStanu());
      }
      // A restore checks that positions and velocities are finite: a snapshot of a finite state
      // restores, one of a non-finite state does not.
      const bool restored = Edit("PrzywrocStan", [&] { set_.PrzywrocStan(saved); });
      if (restored != before.finite)
        Fail(op_, restored ? "PrzywrocStan accepted a snapshot of a non-finite state"
                           : "PrzywrocStan rejected what ZapiszStan wrote of a finite state");
      if (!restored) return;
      RestoreModel(model);
      Unchanged(before, "save, step, restore did not give the state saved");
      if (set_.ZapiszStan() != saved) Fail(op_, "a restored set saves other bytes than it read");
      for (std::size_t k = 0; k < hashes.size(); ++k) {
        if (!StepOnce(dt, alg, true)) Fail(op_, "a restored set rejected a step it took before");
        Check();
        if (set_.SkrotStanu() != hashes[k]) Fail(op_, "a restored set stepped to another state");
      }
    }
  }

  /// Save, then restore a damaged buffer: a corrupted byte, a truncation, a wrong version, a
  /// padded buffer, another type's snapshot are rejected and change nothing; a payload changed
  /// under a recomputed checksum is rejected or gives a valid set.
  void SaveCorruptRestore() {
    const std::uint8_t kind = in_.Byte() % 8;
    const std::size_t where = in_.Raw<std::uint16_t>();
    const std::uint8_t what = in_.Byte();
    FUZZ_TRACE("op %zu save, corrupt (%d at %zu, %d), restore", op_, int(kind), where, int(what));
    if constexpr (HasSnapshots<Set>::value) {
      constexpr std::size_t kHeader = 28;  // magic, version, sizeof(T), D, reserved, length, sum
      const std::vector<std::uint8_t> saved = set_.ZapiszStan();
      if (saved.size() < kHeader) Fail(op_, "a snapshot shorter than its header");
      std::vector<std::uint8_t> bad = saved;
      bool mustFail = true;
      switch (kind) {
        case 0: bad[where % bad.size()] ^= std::uint8_t(what | 1); break;
        case 1: bad.resize(where % bad.size()); break;
        case 2: bad[4 + what % 4] ^= std::uint8_t(1 + (what >> 2)); break;  // the version
        case 3: bad.insert(bad.end(), 1 + what % 8, what); break;
        case 4: bad[8 + what % 2] ^= std::uint8_t(what | 1); break;  // sizeof(T), D
        case 5: {
          // Other bytes under a checksum that matches: the checks of every field.
          mustFail = false;
          if (bad.size() == kHeader) return;
          const std::size_t count = 1 + what % 4;
          for (std::size_t k = 0; k < count; ++k) {
            const std::size_t at = kHeader + (where + 97 * k) % (bad.size() - kHeader);
            bad[at] = in_.Byte();
          }
          const std::uint64_t sum = Fnv1a(bad.data() + kHeader, bad.size() - kHeader);
          for (int i = 0; i < 8; ++i) bad[20 + i] = std::uint8_t(sum >> (8 * i));
          break;
        }
        case 6: {
          using Other = std::conditional_t<std::is_same_v<T, double>,
                                           pointmass::TZbiorPunktowMaterialnych<float, 2>,
                                           pointmass::TZbiorPunktowMaterialnych<double, 3>>;
          using OtherVector = typename Other::Wektor;
          Other other;
          if (what & 1) other.DodajPunkt(1, OtherVector::Zero());
          bad = other.ZapiszStan();
          break;
        }
        default:
          bad.assign(std::size_t(what % 64), 0);
          for (std::uint8_t& x : bad) x = in_.Byte();
          mustFail = bad.size() < kHeader || std::memcmp(bad.data(), "PMSS", 4) != 0;
          break;
      }
      if (!Edit("PrzywrocStan", [&] { set_.PrzywrocStan(bad); })) {
        if (set_.ZapiszStan() != saved) Fail(op_, "a rejected PrzywrocStan changed the set");
        return;
      }
      if (mustFail) Fail(op_, "PrzywrocStan accepted a damaged snapshot");
      ValidRestored();
    }
  }

  /// After a restore of fuzzed fields: the set is one the building calls could have made, and
  /// the model takes the restored counters and status.
  void ValidRestored() {
    const std::size_t n = set_.LiczbaPunktow();
    if (!Finite()) Fail(op_, "a restored set has a non-finite state");
    if (std::size_t(set_.Masy().size()) != n || std::size_t(set_.Predkosci().cols()) != n)
      Fail(op_, "a restored set's matrices disagree in size");
    for (Eigen::Index i = 0; i < set_.Masy().size(); ++i) {
      const T m = set_.Masy()(i);
      if (!std::isfinite(m) || !(m > T(0)) || !std::isfinite(T(1) / m))
        Fail(op_, "a restored set has a mass the building calls reject");
    }
    for (std::size_t s = 0; s < set_.LiczbaSprezyn(); ++s) {
      const pointmass::TOpisSprezyny<T> o = set_.Sprezyna(s);
      const pointmass::TMaterialSprezyny<T>& m = o.material;
      if (o.a >= n || o.b >= n || o.a == o.b || !std::isfinite(m.sztywnosc) ||
          !(m.sztywnosc >= T(0)) || !std::isfinite(m.tlumienie) || !(m.tlumienie >= T(0)) ||
          !std::isfinite(m.dlugoscSwobodna) || !(m.dlugoscSwobodna >= T(0)) ||
          !std::isfinite(m.sztywnosc * m.dlugoscSwobodna))
        Fail(op_, "a restored set has a spring the building calls reject");
    }
    for (std::size_t k = 0; k < set_.LiczbaKotwic(); ++k) {
      const pointmass::TKotwica<T, D> a = set_.OpisKotwicy(k);
      if (a.indeks >= n || !std::isfinite(a.sztywnosc) || !(a.sztywnosc >= T(0)) ||
          !AllFinite(a.polozenie))
        Fail(op_, "a restored set has an anchor the building calls reject");
    }
    if (set_.CzyChwycony() && set_.OpisChwytu()->indeks >= n)
      Fail(op_, "a restored set grabs a point it does not have");
    const T bound = set_.GranicaPredkosci();
    if (!(bound == std::numeric_limits<T>::infinity() || (std::isfinite(bound) && bound > T(0))))
      Fail(op_, "a restored set has a speed bound UstawGranicePredkosci rejects");
    if (!std::isfinite(set_.Czas())) Fail(op_, "a restored set has a non-finite time");
    committed_ = set_.NumerKroku();
    time_ = set_.Czas();
    firstNonFinite_ = set_.Status().krokNieskonczony;
    firstOverBound_ = set_.Status().krokPonadGranica;
    nonFiniteSeen_ = overBoundSeen_ = false;
    std::map<std::size_t, PinModel> pins;
    for (std::size_t i : set_.PunktyPrzypiete()) {
      if (i >= n) Fail(op_, "a restored set pins a point it does not have");
      pins[i] = {Vec::Zero(), {}, false};
    }
    pins_ = std::move(pins);
    prepared_ = Prepared::No;
  }

  enum class Prepared { No, Maybe, Yes };
  struct PinModel {
    Vec at;                      ///< Where a fixed pin holds the point.
    typename Set::Sciezka path;  ///< Or its path.
    bool known = true;           ///< False after restoring a fuzzed snapshot.
  };
  /// What a snapshot restores, besides the set.
  struct Model {
    std::size_t committed, firstNonFinite, firstOverBound;
    bool nonFiniteSeen, overBoundSeen;
    T time;
    std::map<std::size_t, PinModel> pins;
  };
  Model SaveModel() const {
    return {committed_, firstNonFinite_, firstOverBound_, nonFiniteSeen_, overBoundSeen_, time_,
            pins_};
  }
  void RestoreModel(const Model& m) {
    committed_ = m.committed;
    firstNonFinite_ = m.firstNonFinite;
    firstOverBound_ = m.firstOverBound;
    nonFiniteSeen_ = m.nonFiniteSeen;
    overBoundSeen_ = m.overBoundSeen;
    time_ = m.time;
    pins_ = m.pins;
    prepared_ = Prepared::No;  // restoring leaves nothing prepared
  }

  Input& in_;
  Set set_;
  std::size_t op_ = 0, steps_ = 0, stabilityQueries_ = 0;
  // The model the oracle keeps.
  std::size_t committed_ = 0, firstNonFinite_ = 0, firstOverBound_ = 0;
  bool nonFiniteSeen_ = false, overBoundSeen_ = false;
  T time_ = T(0), preparedDt_ = T(0), preparedBound_ = std::numeric_limits<T>::infinity();
  Prepared prepared_ = Prepared::No;
  std::map<std::size_t, PinModel> pins_;
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
#if !POINTMASS_HAS_EXCEPTIONS
  pointmass::UstawObslugeBledu(&NoteRejection);
#endif
  Input in(data, size);
  if (in.Byte() & 1) {
    Run<float, 2>(in).Go();
  } else {
    Run<double, 3>(in).Go();
  }
  return 0;
}
