#pragma once
// Conversions between OpenCASCADE's curve and point types and the project's
// own (geometry/bspline_curve.h). OCC stores a B-spline as distinct knots plus
// multiplicities and 1-based arrays; the project uses one flat, clamped knot
// vector. Only non-rational, non-periodic curves convert: a rational OCC curve
// has weights the project's polynomial curve cannot represent.

#include <Eigen/Core>
#include <string>
#include <vector>

#include <AppParCurves_MultiBSpCurve.hxx>
#include <Geom_BSplineCurve.hxx>
#include <TColStd_Array1OfInteger.hxx>
#include <TColStd_Array1OfReal.hxx>
#include <TColgp_Array1OfPnt.hxx>

#include "geometry/bspline_curve.h"

namespace tpfit {

// Expands OCC's distinct knots and multiplicities into one flat knot vector.
std::vector<double> FlattenOccKnots(const TColStd_Array1OfReal& knots,
                                    const TColStd_Array1OfInteger& multiplicities);

// Copies a Geom_BSplineCurve into *out. Returns false (and says why) for a
// null handle, a rational or periodic curve, or a result that is not a valid
// clamped BSplineCurve.
bool TryConvertOccCurve(const Handle(Geom_BSplineCurve)& occ, BSplineCurve* out,
                        std::string* why);

// Copies curve `curve_index` (1-based, 3-D) of an AppParCurves_MultiBSpCurve
// (the result type of AppDef_BSplineCompute and AppDef_Variational).
bool TryConvertMultiBSpCurve(const AppParCurves_MultiBSpCurve& occ, int curve_index,
                             BSplineCurve* out, std::string* why);

// 1-based OCC point array holding `points` in order.
TColgp_Array1OfPnt ToOccPoints(const std::vector<Eigen::Vector3d>& points);

}  // namespace tpfit
