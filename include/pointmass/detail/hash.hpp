#pragma once
/// \file
/// TSkrot: the 64-bit FNV-1a hash (G. Fowler, L. C. Noll, K.-P. Vo; IETF draft-eastlake-fnv):
/// h = 0xcbf29ce484222325, then for each byte h = (h ^ byte) * 0x100000001b3 (mod 2^64).
/// TStanZbioru::SkrotStanu hashes a set's state with it; a snapshot can checksum its bytes with
/// it. Not a cryptographic hash: it tells states apart, it does not resist an adversary.
///
/// Numbers go in as their IEEE 754 bit patterns, least significant byte first, so that the hash
/// does not depend on the machine's byte order. -0.0 and +0.0 differ (IEEE fixes the sign of every
/// zero, so conforming builds agree on it, and the two behave differently under 1/x or copysign).
/// Every NaN goes in as the one quiet NaN 0x7ff8... (0x7fc0... in float): NaN payloads and signs
/// are not fixed by IEEE and differ between processors (x86's default NaN is negative, ARM's
/// positive), while a NaN state is already a failure the set's Status() reports.

#ifndef POINTMASS_INCLUDING_PUBLIC_HEADER
#error "pointmass/detail headers are internal: include <pointmass/pointmass.hpp>"
#endif

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>

#include "finite.hpp"

namespace pointmass::detail {

class TSkrot {
 public:
  static constexpr std::uint64_t kPoczatek = 0xcbf29ce484222325ull;  ///< FNV-1a's offset basis.
  static constexpr std::uint64_t kMnoznik = 0x100000001b3ull;        ///< The 64-bit FNV prime.

  /// Bytes as they are in memory (a snapshot's buffer).
  void DodajBajty(const void* dane, std::size_t liczba) {
    const unsigned char* bajt = static_cast<const unsigned char*>(dane);
    for (std::size_t i = 0; i < liczba; ++i) skrot_ = (skrot_ ^ bajt[i]) * kMnoznik;
  }
  /// An unsigned integer as its 8 bytes, least significant first.
  void DodajCalkowita(std::uint64_t x) { DodajNajmlodszeBajty(x, 8); }
  /// A float or double as its bit pattern, least significant byte first; NaNs as one quiet NaN.
  template <typename T>
  void DodajLiczbe(T x) {
    using B = TBityLiczby<T>;
    constexpr typename B::Bity kCichyNan =
        B::kWykladnik | (typename B::Bity(1) << (B::kMantysa - 1));
    typename B::Bity bity = B::Z(x);
    // NaN: exponent all ones, mantissa not zero (read off the bits: survives -ffast-math).
    if ((bity & B::kWykladnik) == B::kWykladnik && (bity & ~B::kWykladnik & ~B::kZnak))
      bity = kCichyNan;
    DodajNajmlodszeBajty(bity, sizeof(T));
  }
  /// Every coefficient of m, row by row (for a set's matrices: every x, then every y, then z).
  template <typename M>
  void DodajMacierz(const Eigen::DenseBase<M>& m) {
    for (Eigen::Index i = 0; i < m.rows(); ++i)
      for (Eigen::Index j = 0; j < m.cols(); ++j) DodajLiczbe(m(i, j));
  }
  std::uint64_t Wartosc() const { return skrot_; }

 private:
  void DodajNajmlodszeBajty(std::uint64_t x, std::size_t liczba) {
    for (std::size_t i = 0; i < liczba; ++i)
      skrot_ = (skrot_ ^ ((x >> (8 * i)) & 0xffu)) * kMnoznik;
  }

  std::uint64_t skrot_ = kPoczatek;
};

}  // namespace pointmass::detail
