#pragma once
/// \file
/// TUkladSprezyn: what a set reports of the layout its sweep gives the springs
/// (TZbiorPunktowMaterialnych::UkladSprezyn; the layout itself is detail/spring_layout.hpp).

#include <cstddef>

namespace pointmass {

/// How the springs of a set are laid out for its sweep (TZbiorPunktowMaterialnych::UkladSprezyn).
/// Springs in bands are evaluated as whole SIMD packets straight from the state; the others are
/// gathered one by one, several times slower. Number the points of a lattice row by row (as
/// scenes.hpp does) and nearly every spring lands in a band; a lattice numbered in any other order
/// the sweep numbers row by row itself (przenumerowany).
struct TUkladSprezyn {
  std::size_t pasma = 0;  ///< Bands: a 64-point block's springs of one offset and material.
  std::size_t sprezynyWPasmach = 0;   ///< Springs evaluated in bands.
  std::size_t sprezynyPozostale = 0;  ///< Springs gathered one by one.
  std::size_t bajtySprezyn = 0;  ///< Bytes of the layout a sweep reads (bands, list, offsets) [B].
  /// The sweep numbers the points its own way (along the rows of a grid: a lattice whose points
  /// came in any order gets its row-by-row numbering back), as the user's numbering left at least
  /// a tenth of the springs out of the bands; indices and matrices stay the user's. It gathers r
  /// and v into its numbering and the spring forces back: 3 D sizeof(T) bytes a point more.
  bool przenumerowany = false;
};

}  // namespace pointmass
