#pragma once
// Maps a C^k continuity order (0..2) onto OCC's GeomAbs_Shape.

#include <GeomAbs_Shape.hxx>

namespace tpfit {

inline GeomAbs_Shape ToOccContinuity(int continuity) {
  switch (continuity) {
    case 0:
      return GeomAbs_C0;
    case 1:
      return GeomAbs_C1;
    default:
      return GeomAbs_C2;
  }
}

}  // namespace tpfit
