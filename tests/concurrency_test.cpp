// Concurrency, as docs/thread_safety.md promises it: const queries on one set from several threads
// give the single-threaded results bit for bit (also the first ones on a fresh set); sets stepped
// on several threads at once, each with its own pool, give the bits of each stepped alone; the
// user's callbacks (user force, wind field, path) run on the stepping thread only, whatever the
// pool, and an exception from one leaves the pool working; rejected calls report on their own
// thread. The tsan preset runs these under ThreadSanitizer, which also catches any race the bit
// comparisons would miss. Every oracle is the same work done on one thread.
#include <atomic>
#include <cctype>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <functional>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <type_traits>
#include <vector>

#include "test_support.hpp"

namespace concurrency_test {

using namespace pointmass;
using pointmass_test::Set;
using pointmass_test::Vec;
using pointmass_test::Vector;

// ---- Helpers --------------------------------------------------------------------------------

/// Runs every job on its own thread, all released at once so that they overlap, and joins them.
/// A job must not throw (it would end the process): jobs record what they see, and the test
/// asserts on the main thread.
void RunTogether(const std::vector<std::function<void()>>& jobs) {
  std::atomic<std::size_t> ready{0};
  std::atomic<bool> go{false};
  std::vector<std::thread> threads;
  threads.reserve(jobs.size());
  for (const std::function<void()>& job : jobs)
    threads.emplace_back([&ready, &go, &job] {
      ready.fetch_add(1);
      while (!go.load()) std::this_thread::yield();
      job();
    });
  while (ready.load() < jobs.size()) std::this_thread::yield();
  go.store(true);
  for (std::thread& thread : threads) thread.join();
}

// The bytes of a query's result, compared bit for bit (field by field: no padding bytes).
template <typename X>
std::enable_if_t<std::is_arithmetic_v<X>> Put(std::string& out, X x) {
  char bytes[sizeof(X)];
  std::memcpy(bytes, &x, sizeof(X));
  out.append(bytes, sizeof(X));
}
template <typename Derived>
void Put(std::string& out, const Eigen::DenseBase<Derived>& m) {
  using Scalar = typename Derived::Scalar;
  const Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic> plain = m;  // one layout for all
  Put(out, plain.rows());
  Put(out, plain.cols());
  out.append(reinterpret_cast<const char*>(plain.data()),
             sizeof(Scalar) * std::size_t(plain.size()));
}
void Put(std::string& out, const TDiagnoza& d) {
  Put(out, d.stanSkonczony);
  Put(out, d.krokWGranicyStabilnosci);
}
void Put(std::string& out, const TStatus& s) {
  Put(out, s.krokNieskonczony);
  Put(out, s.punktNieskonczony);
  Put(out, s.krokPonadGranica);
  Put(out, s.punktPonadGranica);
  Put(out, s.krokNiezbiezny);
  Put(out, s.iteracjeNiejawne);
  Put(out, s.residuumNiejawne);
}
void Put(std::string& out, const TUkladSprezyn& u) {
  Put(out, u.pasma);
  Put(out, u.sprezynyWPasmach);
  Put(out, u.sprezynyPozostale);
  Put(out, u.bajtySprezyn);
}
void Put(std::string& out, const std::vector<std::size_t>& v) {
  for (std::size_t x : v) Put(out, x);
}
template <typename T>
void Put(std::string& out, const TGranicaStabilnosci<T>& g) {
  Put(out, g.krok);
  Put(out, g.omegaMax);
  Put(out, g.tlumienieNajwyzszej);
  Put(out, g.stosunekTlumienia);
}
template <typename T>
void Put(std::string& out, const TOpisSprezyny<T>& s) {
  Put(out, s.a);
  Put(out, s.b);
  Put(out, s.material.sztywnosc);
  Put(out, s.material.tlumienie);
  Put(out, s.material.dlugoscSwobodna);
}
template <typename T, int D>
void Put(std::string& out, const TKotwica<T, D>& k) {
  Put(out, k.indeks);
  Put(out, k.sztywnosc);
  Put(out, k.polozenie);
}
template <typename T, int D>
void Put(std::string& out, const std::optional<TOpisChwytu<T, D>>& o) {
  Put(out, o.has_value());
  if (!o) return;
  Put(out, o->indeks);
  Put(out, o->cel);
  Put(out, o->predkoscCelu);
  Put(out, o->sztywnosc);
  Put(out, o->tlumienie);
}
template <typename T, int D>
void Put(std::string& out, const std::vector<TKontakt<T, D>>& kontakty) {
  for (const TKontakt<T, D>& k : kontakty) {
    Put(out, k.punkt);
    Put(out, k.zderzacz);
    Put(out, k.normalna);
    Put(out, k.glebokosc);
    Put(out, k.impuls);
    Put(out, k.skokPolozenia);
    Put(out, k.skokPredkosci);
  }
}
template <typename... X>
std::string Of(const X&... x) {
  std::string out;
  (Put(out, x), ...);
  return out;
}

/// What a step leaves: the state, its instant, and what the step reported.
template <typename T, int D>
std::string StateBytes(const Set<T, D>& s) {
  return Of(s.Polozenia(), s.Predkosci(), s.Czas(), s.NumerKroku(), s.LiczbaKontaktow(), s.Status(),
            s.PracaSilZewnetrznychKroku());
}
/// Bit-equal states, or the largest difference of the positions and velocities.
template <typename T, int D>
::testing::AssertionResult SameBits(const Set<T, D>& a, const Set<T, D>& b) {
  if (StateBytes(a) == StateBytes(b)) return ::testing::AssertionSuccess();
  if (a.Polozenia().cols() != b.Polozenia().cols())
    return ::testing::AssertionFailure() << "point counts differ";
  return ::testing::AssertionFailure()
         << "states differ: |dr| <= " << (a.Polozenia() - b.Polozenia()).cwiseAbs().maxCoeff()
         << ", |dv| <= " << (a.Predkosci() - b.Predkosci()).cwiseAbs().maxCoeff() << ", steps "
         << a.NumerKroku() << " and " << b.NumerKroku();
}

// ---- Scenes ---------------------------------------------------------------------------------

/// A small lattice (5^D points, neighbour springs under tension) with every force, pin and plane
/// a set can hold, the wind's field and a user force among them (both pure functions, so safe
/// to call from several threads), not yet stepped: the spring layout is not built, no force is
/// cached (defect 8's "fresh set").
template <typename T, int D>
Set<T, D> BusySet() {
  using V = Vector<T, D>;
  constexpr std::size_t n = 5, count = D == 3 ? n * n * n : n * n;
  Set<T, D> set;
  for (std::size_t p = 0; p < count; ++p) {
    const double i = double(p % n), j = double(p / n % n), k = double(p / (n * n));
    set.DodajPunkt(T(0.01) * T(1 + p % 3), Vec<T, D>(0.1 * i, 0.5 + 0.1 * j, 0.1 * k),
                   Vec<T, D>(0.3 * j, -0.2 * i, 0.1 * (i - k)));
  }
  const auto join = [&](std::size_t a, std::size_t b) {
    set.DodajSprezyne(a, b, T(50 + double(a % 7)), T(0.05),
                      T(0.9) * (set.Polozenie(b) - set.Polozenie(a)).norm());
  };
  for (std::size_t p = 0; p < count; ++p) {
    if (p % n + 1 < n) join(p, p + 1);
    if (p / n % n + 1 < n) join(p, p + n);
    if (p % n + 1 < n && p / n % n + 1 < n) join(p, p + n + 1);
    if (D == 3 && p + n * n < count) join(p, p + n * n);
  }
  set.UstawGrawitacje(Vec<T, D>(0, -9.81, 0));
  set.UstawOporLiniowy(T(0.01));
  set.DodajKotwice(1, T(20), Vec<T, D>(0.1, 0.4, 0));
  set.ChwycPunkt(count - 1, set.Polozenie(count - 1) + Vec<T, D>(0, 0.1, 0), T(30), T(0.5));
  TWiatr<T, D> wind;
  wind.wspolczynnik = T(0.02);
  wind.pole = [](const V& r, T t) { return V(Vec<T, D>(1, 0, 0) * (r(1) + t)); };
  set.UstawSile(wind);
  set.UstawSileUzytkownika([](std::size_t i, const V& r, const V& v, T t) {
    return V(T(-0.1) * r - T(0.001) * T(i % 4) * v + Vec<T, D>(0, 0, 0.01) * t);
  });
  set.PrzypnijPunkt(0);
  set.PrzypnijPunkt(n - 1, [](T t) { return V(Vec<T, D>(0.4, 0.5, 0) + V::Constant(T(0.1) * t)); });
  set.DodajZderzacz({TPlaszczyzna<T, D>{Vec<T, D>(0, 0.4995, 0)}});
  set.UstawGranicePredkosci(T(0.5));  // some points are faster: Status() has something to say
  set.UstawZapisKontaktow(true);
  return set;
}

/// BusySet after a few steps: the layout built, the force cached, contacts and the external
/// work of the last step recorded.
template <typename T, int D>
Set<T, D> SteppedBusySet() {
  Set<T, D> set = BusySet<T, D>();
  const T dt = T(0.2) * set.MaksymalnyStabilnyKrokBezTlumienia();
  for (int s = 0; s < 5; ++s) {
    set.DodajSileZewnetrzna(2, Vec<T, D>(0.01, 0, 0));
    set.Krok(dt, Algorytm::VelocityVerlet);
  }
  return set;
}

/// The jelly cube over a floor with every built-in force (gravity, drag, an anchor, the grab, a
/// pinned point, the floor it lands on, a spin so that the springs work): 14^3 points and their
/// springs, above the size where a set uses its threads (detail/partition.hpp).
template <typename T>
Set<T> LargeCube() {
  constexpr std::size_t n = 14;
  sceny::TUstawieniaKostkiNadPodloga<T> scenario;
  scenario.kostka.liczbaNaKrawedz = n;
  scenario.kostka.srodek = Vector<T>(T(0), T(0.50005), T(0));  // lands in its second step
  scenario.oporLiniowy = T(0.001);
  scenario.sztywnoscChwytu = T(50);
  scenario.tlumienieChwytu = T(1);
  Set<T> set = sceny::KostkaNadPodloga(scenario);
  for (std::size_t i = 0; i < set.LiczbaPunktow(); ++i)
    set.UstawPredkosc(
        i, Vector<T>(T(0.5) * set.Polozenie(i).y(), T(-1), T(-0.5) * set.Polozenie(i).x()));
  set.DodajKotwice(1, T(10), set.Polozenie(1));
  set.PrzypnijPunkt(sceny::IndeksKostki(n, 0, n - 1, 0));
  return set;
}
template <typename T>
T SafeStep(const Set<T>& set) {
  return set.MaksymalnyStabilnyKrokBezTlumienia() / T(4);
}
/// Large enough for its pool to work: below that, the tests below would prove nothing.
template <typename T>
bool UsesItsThreads(const Set<T>& set) {
  return set.LiczbaPunktow() + set.LiczbaSprezyn() >= detail::kProgWatkow;
}

// ---- (a) Const queries from several threads on one set -------------------------------------

template <typename S>
struct Query {
  std::string name;  ///< The member's name first: the coverage test reads it up to '(' or '<'.
  std::function<std::string(const S&)> run;
};

/// Every public const member of the set (set_state.hpp, point_set.hpp), each with its arguments.
template <typename T, int D>
std::vector<Query<Set<T, D>>> ConstQueries() {
  using S = Set<T, D>;
  std::vector<Query<S>> q = {
      {"LiczbaPunktow", [](const S& s) { return Of(s.LiczbaPunktow()); }},
      {"LiczbaSprezyn", [](const S& s) { return Of(s.LiczbaSprezyn()); }},
      {"Polozenie(every i)",
       [](const S& s) {
         std::string out;
         for (std::size_t i = 0; i < s.LiczbaPunktow(); ++i) Put(out, s.Polozenie(i));
         return out;
       }},
      {"Predkosc(every i)",
       [](const S& s) {
         std::string out;
         for (std::size_t i = 0; i < s.LiczbaPunktow(); ++i) Put(out, s.Predkosc(i));
         return out;
       }},
      {"Masa(every i)",
       [](const S& s) {
         std::string out;
         for (std::size_t i = 0; i < s.LiczbaPunktow(); ++i) Put(out, s.Masa(i));
         return out;
       }},
      {"Polozenia", [](const S& s) { return Of(s.Polozenia()); }},
      {"Predkosci", [](const S& s) { return Of(s.Predkosci()); }},
      {"Masy", [](const S& s) { return Of(s.Masy()); }},
      {"Czas", [](const S& s) { return Of(s.Czas()); }},
      {"NumerKroku", [](const S& s) { return Of(s.NumerKroku()); }},
      {"SkrotStanu", [](const S& s) { return Of(s.SkrotStanu()); }},
      {"Grawitacja", [](const S& s) { return Of(s.Grawitacja()); }},
      {"OporLiniowy", [](const S& s) { return Of(s.OporLiniowy()); }},
      {"FunkcjaSilyUzytkownika(3, r, v, t)",
       [](const S& s) {
         if (!s.FunkcjaSilyUzytkownika()) return Of(false);
         return Of(s.FunkcjaSilyUzytkownika()(3, s.Polozenie(3), s.Predkosc(3), s.Czas()));
       }},
      {"LiczbaKotwic", [](const S& s) { return Of(s.LiczbaKotwic()); }},
      {"OpisKotwicy(0)", [](const S& s) { return Of(s.OpisKotwicy(0)); }},
      {"LiczbaKontaktow", [](const S& s) { return Of(s.LiczbaKontaktow()); }},
      {"PunktyPrzypiete", [](const S& s) { return Of(s.PunktyPrzypiete()); }},
      {"PracaSilZewnetrznychKroku", [](const S& s) { return Of(s.PracaSilZewnetrznychKroku()); }},
      {"Kontakty", [](const S& s) { return Of(s.Kontakty()); }},
      {"Zderzacze",
       [](const S& s) {
         std::string out;
         for (const TZderzacz<T, D>& z : s.Zderzacze()) {
           const TOdleglosc<T, D> od = z.Odleglosc(TWektor<T, D>::Zero());
           Put(out, od.odleglosc);
           Put(out, od.normalna);
           Put(out, z.predkosc);
         }
         return out;
       }},
      {"Promien(3)", [](const S& s) { return Of(s.Promien(3)); }},
      {"Cialo(3)", [](const S& s) { return Of(s.Cialo(3)); }},
      {"ZderzeniaPunktow",
       [](const S& s) {
         const TZderzeniaPunktow<T>& z = s.ZderzeniaPunktow();
         return Of(z.wlaczone, z.restytucja, z.tarcie, z.wCiele);
       }},
      {"Rozrywanie", [](const S& s) { return Of(s.Rozrywanie().wydluzenie, s.Rozrywanie().sila); }},
      {"Zerwane",
       [](const S& s) {
         std::string out;
         for (const TZerwanaSprezyna<T>& z : s.Zerwane()) {
           Put(out, z.indeks);
           Put(out, z.opis);
           Put(out, z.energia);
         }
         return out;
       }},
      {"Sprezyna(every s)",
       [](const S& s) {
         std::string out;
         for (std::size_t k = 0; k < s.LiczbaSprezyn(); ++k) Put(out, s.Sprezyna(k));
         return out;
       }},
      {"DlugoscSprezyny(every s)",
       [](const S& s) {
         std::string out;
         for (std::size_t k = 0; k < s.LiczbaSprezyn(); ++k) Put(out, s.DlugoscSprezyny(k));
         return out;
       }},
      {"UkladSprezyn", [](const S& s) { return Of(s.UkladSprezyn()); }},
      {"EnergiaKinetyczna", [](const S& s) { return Of(s.EnergiaKinetyczna()); }},
      {"EnergiaPotencjalnaSprezyn", [](const S& s) { return Of(s.EnergiaPotencjalnaSprezyn()); }},
      {"EnergiaPotencjalnaGrawitacji",
       [](const S& s) { return Of(s.EnergiaPotencjalnaGrawitacji()); }},
      {"EnergiaPotencjalnaKotwic", [](const S& s) { return Of(s.EnergiaPotencjalnaKotwic()); }},
      {"EnergiaPotencjalnaChwytu", [](const S& s) { return Of(s.EnergiaPotencjalnaChwytu()); }},
      {"EnergiaPotencjalna", [](const S& s) { return Of(s.EnergiaPotencjalna()); }},
      {"EnergiaCalkowita", [](const S& s) { return Of(s.EnergiaCalkowita()); }},
      {"Ped", [](const S& s) { return Of(s.Ped()); }},
      {"MomentPedu", [](const S& s) { return Of(s.MomentPedu()); }},
      {"SrodekMasy", [](const S& s) { return Of(s.SrodekMasy()); }},
      {"MaksymalnyStabilnyKrokBezTlumienia",
       [](const S& s) { return Of(s.MaksymalnyStabilnyKrokBezTlumienia()); }},
      {"Status", [](const S& s) { return Of(s.Status()); }},
      {"GranicaPredkosci", [](const S& s) { return Of(s.GranicaPredkosci()); }},
      {"OstatniAlgorytm", [](const S& s) { return Of(int(s.OstatniAlgorytm())); }},
      {"UstawieniaNiejawnegoEulera",
       [](const S& s) {
         return Of(s.UstawieniaNiejawnegoEulera().tolerancja,
                   s.UstawieniaNiejawnegoEulera().iteracjeNajwyzej);
       }},
      {"Diagnoza", [](const S& s) { return Of(s.Diagnoza()); }},
      {"ObliczSily(the state)",
       [](const S& s) {
         typename S::Macierz sila;
         s.ObliczSily(s.Polozenia(), s.Predkosci(), s.Czas(), sila);
         return Of(sila);
       }},
      {"Sila<TWiatr> (its field at point 2)",
       [](const S& s) {
         const TWiatr<T, D>& wind = s.template Sila<TWiatr>();
         return Of(wind.wspolczynnik, wind.PredkoscPowietrza(s.Polozenie(2), s.Czas()));
       }},
      {"Sily",
       [](const S& s) {
         return Of(s.Sily().TylkoJedenWatek(),
                   s.Sily().template Pobierz<TOporLiniowy<T, D>>().wspolczynnik);
       }},
      {"CzyChwycony", [](const S& s) { return Of(s.CzyChwycony()); }},
      {"OpisChwytu", [](const S& s) { return Of(s.OpisChwytu()); }},
      {"LiczbaWatkow", [](const S& s) { return Of(s.LiczbaWatkow()); }},
      // point_set.hpp's one const member: a snapshot of the whole state.
      {"ZapiszStan",
       [](const S& s) {
         const std::vector<std::uint8_t> bytes = s.ZapiszStan();
         return std::string(bytes.begin(), bytes.end());
       }},
  };
  for (Algorytm algorithm : WszystkieAlgorytmy) {
    const std::string name(NazwaAlgorytmu(algorithm));
    q.push_back({"GranicaStabilnosci(" + name + ")",
                 [algorithm](const S& s) { return Of(s.GranicaStabilnosci(algorithm)); }});
    q.push_back({"MaksymalnyStabilnyKrok(" + name + ")",
                 [algorithm](const S& s) { return Of(s.MaksymalnyStabilnyKrok(algorithm)); }});
  }
#if POINTMASS_HAS_EXCEPTIONS
  // A rejected const call throws on its own thread, with its own message.
  q.push_back({"Polozenie(a bad index)", [](const S& s) {
                 try {
                   return Of(s.Polozenie(s.LiczbaPunktow()));
                 } catch (const std::invalid_argument& e) {
                   return std::string(e.what());
                 }
               }});
#endif
  return q;
}

template <typename C>
class ConcurrencyTest : public ::testing::Test {};
TYPED_TEST_SUITE(ConcurrencyTest, pointmass_test::AllConfigs);

TYPED_TEST(ConcurrencyTest, ConstQueriesFromSeveralThreadsGiveTheSingleThreadedBits) {
  using T = typename TypeParam::Scalar;
  constexpr int D = TypeParam::kDim;
  constexpr std::size_t kThreads = 4, kRounds = 3;
  const auto queries = ConstQueries<T, D>();
  for (int kind = 0; kind < 3; ++kind) {
    const bool stepped = kind > 0;
    SCOPED_TRACE(kind == 0 ? "a fresh set" : kind == 1 ? "a stepped set" : "points added to it");
    const auto make = [kind] {
      if (kind == 0) return BusySet<T, D>();
      Set<T, D> s = SteppedBusySet<T, D>();
      // Points added after a step wait aside until a read merges them (detail/set_points.hpp):
      // here the threads' first queries (and a copy) race to merge them.
      for (int p = 0; kind == 2 && p < 3; ++p) {
        const std::size_t i =
            s.DodajPunkt(T(0.02), Vec<T, D>(0.05 * p, 0.9, 0), Vec<T, D>(0, 0.1 * p, 0));
        s.DodajSprezyne(i - 1, i, T(40), T(0.05));
      }
      return s;
    };
    const Set<T, D> set = make();
    // The oracle: every query once on one thread, on a set built alike, so that the threads
    // below make the first calls on `set` itself (a fresh set's layout is then still unbuilt;
    // a copy would merge the points aside).
    const Set<T, D> copy = make();
    std::vector<std::string> expected;
    for (const auto& query : queries) expected.push_back(query.run(copy));
    if (stepped) {
      ASSERT_NE(set.Status().krokPonadGranica, 0u) << "the set was meant to be fast";
      ASSERT_GT(set.LiczbaKontaktow(), 0u) << "the set was meant to touch its plane";
    }
    std::vector<std::vector<std::string>> wrong(kThreads + 1);
    std::vector<std::function<void()>> jobs;
    // One thread copies the set while the others query it.
    jobs.push_back([&] {
      const Set<T, D> copied = set;
      for (std::size_t i = 0; i < queries.size(); ++i)
        if (queries[i].run(copied) != expected[i]) wrong[kThreads].push_back(queries[i].name);
    });
    for (std::size_t t = 0; t < kThreads; ++t)
      jobs.push_back([&, t] {
        // Each thread in its own order, so that different queries overlap.
        for (std::size_t r = 0; r < kRounds; ++r)
          for (std::size_t k = 0; k < queries.size(); ++k) {
            const std::size_t i = (k * (2 * t + 1) + 5 * r) % queries.size();
            if (queries[i].run(set) != expected[i]) wrong[t].push_back(queries[i].name);
          }
      });
    RunTogether(jobs);
    for (std::size_t t = 0; t <= kThreads; ++t) {
      std::ostringstream names;
      for (const std::string& name : wrong[t]) names << name << "; ";
      EXPECT_TRUE(wrong[t].empty()) << (t == kThreads ? "the copy" : "thread " + std::to_string(t))
                                    << " differs in: " << names.str();
    }
  }
}

/// The public const members of class `name` in a header of the library, read off its lines (one
/// declaration a line, as clang-format lays them out; access labels indented by one space).
std::set<std::string> PublicConstMembers(const std::string& header, const std::string& name) {
  std::ifstream file(std::string(POINTMASS_SOURCE_DIR "/include/pointmass/") + header);
  std::set<std::string> members;
  bool inClass = false, inPublic = false;
  for (std::string line; std::getline(file, line);) {
    if (line.find("class " + name + " ") == 0) inClass = true;
    if (!inClass) continue;
    if (line.find("};") == 0) break;
    if (line.find(" public:") == 0) inPublic = true;
    if (line.find(" protected:") == 0 || line.find(" private:") == 0) inPublic = false;
    const std::size_t first = line.find_first_not_of(' ');
    if (first == std::string::npos || line.compare(first, 2, "//") == 0) continue;  // a comment
    const std::size_t open = line.find('('), konst = line.find(") const");
    if (!inPublic || open == std::string::npos || konst == std::string::npos || konst < open)
      continue;
    std::size_t begin = open;
    while (begin > 0 &&
           (std::isalnum(static_cast<unsigned char>(line[begin - 1])) || line[begin - 1] == '_'))
      --begin;
    members.insert(line.substr(begin, open - begin));
  }
  return members;
}

TEST(ConcurrencyCoverage, EveryPublicConstMemberOfTheSetIsQueried) {
  // The public const members of TStanZbioru and TZbiorPunktowMaterialnych, read off their headers,
  // must each have a query above: a const member added to a header fails here until it has one.
  std::set<std::string> queried;
  for (const auto& query : ConstQueries<double, 3>())
    queried.insert(query.name.substr(0, query.name.find_first_of("(< ")));
  std::set<std::string> members = PublicConstMembers("set_state.hpp", "TStanZbioru");
  EXPECT_GE(members.size(), 40u) << "set_state.hpp's layout changed: read it again";
  for (const std::string& member : PublicConstMembers("point_set.hpp", "TZbiorPunktowMaterialnych"))
    members.insert(member);
  for (const std::string& member : members)
    EXPECT_EQ(queried.count(member), 1u) << member << " has no concurrent query";
}

// ---- (b) Different sets stepped on different threads at once ------------------------------

template <typename T>
class ConcurrencySteppingTest : public ::testing::Test {};
TYPED_TEST_SUITE(ConcurrencySteppingTest, pointmass_test::Scalars);

TYPED_TEST(ConcurrencySteppingTest, TwoSetsSteppedAtOnceGiveTheBitsOfEachSteppedAlone) {
  // Two sets, each on two pool threads, stepped from two threads at once: four threads at work.
  // The oracle is each set stepped alone, on one thread.
  using T = TypeParam;
  Set<T> first = LargeCube<T>();
  ASSERT_TRUE(UsesItsThreads(first));
  first.UstawLiczbeWatkow(2);
  Set<T> second = first;  // a copy has its own pool of as many threads, never a shared one
  ASSERT_EQ(second.LiczbaWatkow(), 2u);
  second.UstawGrawitacje(Vector<T>(T(0), T(-5), T(1)));
  const std::vector<std::size_t> pinned = second.PunktyPrzypiete();
  for (std::size_t i = 0; i < second.LiczbaPunktow(); ++i)
    if (std::find(pinned.begin(), pinned.end(), i) == pinned.end())  // a pin sets its own
      second.UstawPredkosc(i, -first.Predkosc(i));
  const T dt = SafeStep(first);
  std::size_t touches = 0;  // points on the floor, summed over the steps of `first` alone
  const auto run = [dt](Set<T>& set, Algorytm algorithm, std::size_t& contacts) {
    for (int s = 0; s < 4; ++s) {
      set.DodajSileZewnetrzna(3, Vector<T>(T(0.01), T(0), T(0)));
      set.Krok(dt, algorithm);
      contacts += set.LiczbaKontaktow();
    }
  };
  for (Algorytm algorithm : WszystkieAlgorytmy) {
    SCOPED_TRACE(std::string(NazwaAlgorytmu(algorithm)));
    Set<T> firstAlone = first, secondAlone = second;
    firstAlone.UstawLiczbeWatkow(1);
    secondAlone.UstawLiczbeWatkow(1);
    std::size_t ignored[3] = {};
    run(firstAlone, algorithm, touches);
    run(secondAlone, algorithm, ignored[0]);
    RunTogether(
        {[&] { run(first, algorithm, ignored[1]); }, [&] { run(second, algorithm, ignored[2]); }});
    EXPECT_TRUE(SameBits(first, firstAlone));
    EXPECT_TRUE(SameBits(second, secondAlone));
    EXPECT_FALSE(SameBits(first, second)) << "the two sets were meant to move differently";
    // (Not Diagnoza(): its stability limit of the large cube is slow under ThreadSanitizer.)
    EXPECT_EQ(first.Status().krokNieskonczony + second.Status().krokNieskonczony, 0u);
  }
  EXPECT_GT(touches, 0u) << "the cube was meant to land on the floor";
}

TYPED_TEST(ConcurrencySteppingTest, TheStatusNamesTheLeastFastPointOnOneThreadOrTwo) {
  // Two free points far apart in the numbering (in the two threads' parts) pass the speed bound
  // in the first step: the status names the lower, on one thread or two, under every algorithm.
  // The blocks note what they find from both threads at once, and the least is kept.
  using T = TypeParam;
  for (Algorytm algorithm : WszystkieAlgorytmy) {
    SCOPED_TRACE(std::string(NazwaAlgorytmu(algorithm)));
    for (std::size_t threads : {std::size_t(1), std::size_t(2)}) {
      Set<T> set = LargeCube<T>();
      ASSERT_TRUE(UsesItsThreads(set));
      set.UstawLiczbeWatkow(threads);
      // No pin and no contact in this step: what the blocks note is the status.
      for (std::size_t i : set.PunktyPrzypiete()) set.OdepnijPunkt(i);
      const std::size_t low = 7, high = set.LiczbaPunktow() - 7;
      set.UstawGranicePredkosci(T(100));
      set.UstawPredkosc(low, Vector<T>(T(400), T(0), T(0)));
      set.UstawPredkosc(high, Vector<T>(T(0), T(0), T(400)));
      set.Krok(SafeStep(set), algorithm);
      ASSERT_EQ(set.LiczbaKontaktow(), 0u);
      EXPECT_EQ(set.Status().krokPonadGranica, 1u) << threads << " threads";
      EXPECT_EQ(set.Status().punktPonadGranica, low) << threads << " threads";
    }
  }
}

TYPED_TEST(ConcurrencySteppingTest, ASetQueriedWhileAnotherIsSteppedGivesTheQuietResults) {
  // Different sets share nothing: queries on one while another steps on its pool.
  using T = TypeParam;
  Set<T> stepped = LargeCube<T>();
  ASSERT_TRUE(UsesItsThreads(stepped));
  stepped.UstawLiczbeWatkow(2);
  const Set<T> queried = LargeCube<T>();
  const auto queries = ConstQueries<T, 3>();
  // Lanczos over the large cube is slow under ThreadSanitizer; the small set's test has them.
  const auto cheap = [](const std::string& name) {
    return name.find("Stabiln") == std::string::npos;
  };
  std::vector<std::string> expected;
  for (const auto& query : queries)
    if (cheap(query.name)) expected.push_back(query.run(queried));
  Set<T> alone = stepped;
  alone.UstawLiczbeWatkow(1);
  const T dt = SafeStep(stepped);
  for (int s = 0; s < 8; ++s) alone.Krok(dt, Algorytm::VelocityVerlet);
  std::vector<std::string> seen;
  RunTogether({[&] {
                 for (int s = 0; s < 8; ++s) stepped.Krok(dt, Algorytm::VelocityVerlet);
               },
               [&] {
                 for (const auto& query : queries)
                   if (cheap(query.name)) seen.push_back(query.run(queried));
               }});
  EXPECT_TRUE(seen == expected);
  EXPECT_TRUE(SameBits(stepped, alone));
}

// ---- (c) The user's callbacks under the pool ------------------------------------------------

/// Where a callback ran, kept without any synchronisation of its own: were the library to call
/// the callback from two threads at once, these plain writes would race (ThreadSanitizer reports
/// it), and a call from any thread but the stepping one is counted in `elsewhere`.
struct CallLog {
  std::thread::id stepping;  ///< Set by the thread that is about to step.
  std::size_t calls = 0, elsewhere = 0;
  void Note() {
    ++calls;
    if (std::this_thread::get_id() != stepping) ++elsewhere;
  }
  void Start() { *this = CallLog{std::this_thread::get_id()}; }
};
struct CallLogs {
  CallLog force, field, path;
  void Start() {
    force.Start();
    field.Start();
    path.Start();
  }
};

/// A user force, a wind field and a path, none of them thread-safe, logging every call. Each set
/// gets its own (a copy of a set copies its functions, and with them what they point to).
template <typename T>
void AddCallbacks(Set<T>& set, CallLogs& logs) {
  using V = Vector<T>;
  set.UstawSileUzytkownika([&logs](std::size_t i, const V& r, const V&, T t) {
    logs.force.Note();
    return V(T(0.001) * T(i % 5) * V(-r.z(), T(0), r.x()) + V(T(0), T(0), T(0.01) * t));
  });
  TWiatr<T, 3> wind;
  wind.wspolczynnik = T(0.002);
  wind.pole = [&logs](const V& r, T t) {
    logs.field.Note();
    return V(T(1) + t, T(0), T(0.5) * r.y());
  };
  set.UstawSile(wind);
  set.PrzypnijPunkt(5, [&logs](T t) {
    logs.path.Note();
    return V(T(-0.5) + T(0.1) * t, T(0.5), T(-0.5));
  });
}
template <typename T>
void RemoveForceCallbacks(Set<T>& set) {
  set.UstawSileUzytkownika({});
  set.UstawSile(TWiatr<T, 3>{});
}

TYPED_TEST(ConcurrencySteppingTest, CallbacksRunOnlyOnTheSteppingThreadWhateverThePool) {
  // forces/user.hpp: a set whose forces call the user's code steps on one thread, since that
  // code may not be thread-safe. The callbacks here are not: a set with two pool threads, stepped
  // from a thread of its own, must call them from that thread only, as often as the same set on
  // one thread calls them, and reach the same bits. Then, the force callbacks removed, the pool
  // works again while the path is still called on the stepping thread only.
  using T = TypeParam;
  const Set<T> base = LargeCube<T>();
  ASSERT_TRUE(UsesItsThreads(base));
  const T dt = SafeStep(base);
  for (Algorytm algorithm : WszystkieAlgorytmy) {
    SCOPED_TRACE(std::string(NazwaAlgorytmu(algorithm)));
    CallLogs aloneLogs, threadedLogs;
    Set<T> alone = base, threaded = base;
    threaded.UstawLiczbeWatkow(2);
    AddCallbacks(alone, aloneLogs);
    AddCallbacks(threaded, threadedLogs);
    EXPECT_TRUE(threaded.Sily().TylkoJedenWatek());
    const auto run = [&](Set<T>& set, CallLogs& logs, bool withForces) {
      logs.Start();
      if (!withForces) RemoveForceCallbacks(set);
      for (int s = 0; s < 6; ++s) set.Krok(dt, algorithm);
    };
    for (bool withForces : {true, false}) {
      SCOPED_TRACE(withForces ? "user force, wind field and path" : "the path only");
      run(alone, aloneLogs, withForces);
      RunTogether({[&] { run(threaded, threadedLogs, withForces); }});
      EXPECT_TRUE(SameBits(threaded, alone));
      EXPECT_EQ(threadedLogs.path.calls, aloneLogs.path.calls);
      EXPECT_GT(threadedLogs.path.calls, 0u);
      EXPECT_EQ(threadedLogs.path.elsewhere, 0u);
      EXPECT_EQ(threadedLogs.force.elsewhere + threadedLogs.field.elsewhere, 0u);
      EXPECT_EQ(threadedLogs.force.calls, aloneLogs.force.calls);
      EXPECT_EQ(threadedLogs.field.calls, aloneLogs.field.calls);
      if (withForces) {
        // Every point at least once a step: the callbacks were really called, and on no worker.
        EXPECT_GE(threadedLogs.force.calls, 6 * threaded.LiczbaPunktow());
        EXPECT_GE(threadedLogs.field.calls, 6 * threaded.LiczbaPunktow());
      } else {
        EXPECT_EQ(threadedLogs.force.calls + threadedLogs.field.calls, 0u);
        EXPECT_FALSE(threaded.Sily().TylkoJedenWatek());
      }
    }
  }
}

#if POINTMASS_HAS_EXCEPTIONS
TYPED_TEST(ConcurrencySteppingTest, AUserForceThatThrowsLeavesTheStateAndThePoolWorking) {
  // The exception leaves the step on the stepping thread (the pool never runs user code), the
  // state as it was, and the pool ready for the next step: the same bits as a one-thread set
  // that never saw the throwing force.
  using T = TypeParam;
  using V = Vector<T>;
  Set<T> threaded = LargeCube<T>();
  ASSERT_TRUE(UsesItsThreads(threaded));
  threaded.UstawLiczbeWatkow(2);
  Set<T> alone = threaded;
  alone.UstawLiczbeWatkow(1);
  const T dt = SafeStep(threaded);
  for (int s = 0; s < 3; ++s)
    for (Set<T>* set : {&threaded, &alone}) set->Krok(dt, Algorytm::VelocityVerlet);
  std::size_t calls = 0;
  threaded.UstawSileUzytkownika([&calls](std::size_t, const V&, const V&, T) -> V {
    if (++calls == 1000) throw std::runtime_error("the game's force failed");
    return V::Zero();
  });
  const std::string before = StateBytes(threaded);
  EXPECT_THROW(threaded.Krok(dt, Algorytm::VelocityVerlet), std::runtime_error);
  EXPECT_EQ(calls, 1000u);
  EXPECT_TRUE(StateBytes(threaded) == before);
  threaded.UstawSileUzytkownika({});
  alone.UstawSileUzytkownika({});  // the same change: both evaluate F(t) afresh
  for (int s = 0; s < 5; ++s)
    for (Set<T>* set : {&threaded, &alone}) set->Krok(dt, Algorytm::VelocityVerlet);
  EXPECT_TRUE(SameBits(threaded, alone));
}
#endif

// ---- Rejected calls from several threads -----------------------------------------------------

#if !POINTMASS_HAS_EXCEPTIONS
std::atomic<std::size_t> g_handled{0};
std::string& ThreadMessage() {
  thread_local std::string message;
  return message;
}
#endif

TEST(ConcurrencyErrors, RejectedCallsOnDifferentSetsReportOnTheirOwnThread) {
  // With exceptions each thread catches its own. Without, the one process-wide handler,
  // installed before the threads start, is called on the thread of each rejected call, from
  // several threads at once: the handler must be thread-safe (this one keeps a thread_local
  // message and an atomic count).
  constexpr std::size_t kThreads = 4, kCalls = 50;
  std::vector<Set<double>> sets(kThreads, BusySet<double, 3>());
  std::vector<std::size_t> reported(kThreads, 0);
  std::vector<std::string> last(kThreads);
#if !POINTMASS_HAS_EXCEPTIONS
  g_handled = 0;
  const ObslugaBledu previous = UstawObslugeBledu([](const char* message) {
    g_handled.fetch_add(1);
    ThreadMessage() = message;
  });
#endif
  std::vector<std::function<void()>> jobs;
  for (std::size_t t = 0; t < kThreads; ++t)
    jobs.push_back([&, t] {
      for (std::size_t c = 0; c < kCalls; ++c) {
        const double gamma = -double(t + 1);
#if POINTMASS_HAS_EXCEPTIONS
        try {
          sets[t].UstawOporLiniowy(gamma);
        } catch (const std::invalid_argument& e) {
          ++reported[t];
          last[t] = e.what();
        }
#else
        ThreadMessage().clear();
        sets[t].UstawOporLiniowy(gamma);
        if (!ThreadMessage().empty()) ++reported[t];
        last[t] = ThreadMessage();
#endif
      }
    });
  RunTogether(jobs);
#if !POINTMASS_HAS_EXCEPTIONS
  UstawObslugeBledu(previous);
  EXPECT_EQ(g_handled.load(), kThreads * kCalls);
#endif
  for (std::size_t t = 0; t < kThreads; ++t) {
    EXPECT_EQ(reported[t], kCalls) << "thread " << t;
    const std::string own = "gamma = " + std::to_string(-int(t + 1)) + " ";
    EXPECT_NE(last[t].find("UstawOporLiniowy"), std::string::npos) << last[t];
    EXPECT_NE(last[t].find(own), std::string::npos) << last[t] << " is not thread " << t << "'s";
    EXPECT_EQ(sets[t].OporLiniowy(), 0.01) << "a rejected call changed the set";
  }
}

}  // namespace concurrency_test
