// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 The FlowRep developers.
#ifndef CGAL_FLOWREP_COMPUTE_PRINCIPAL_CURVATURES_H
#define CGAL_FLOWREP_COMPUTE_PRINCIPAL_CURVATURES_H

/// \file compute_principal_curvatures.h
/// \ingroup PkgFlowRepRef
/// Per-vertex principal curvatures and directions by jet fitting (stage 1 of
/// thesis §7.1.1), with the third- and fourth-order coefficients
/// that `CGAL::Ridge_approximation` needs.

#include <CGAL/FlowRep/Mesh_context.h>
#include <CGAL/FlowRep/internal/vertex_rings.h>
#include <CGAL/FlowRep/internal/worker_pool.h>

#include <CGAL/Eigen_matrix.h>
#include <CGAL/Eigen_svd.h>
#include <CGAL/Eigen_vector.h>
#include <CGAL/Monge_via_jet_fitting.h>
#include <CGAL/Named_function_parameters.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <boost/property_map/property_map.hpp>

#include <Eigen/QR>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstddef>
#include <limits>
#include <stdexcept>
#include <vector>

namespace CGAL {
namespace FlowRep {

/// \ingroup PkgFlowRepRef
/// The least-squares solver of the jet fit (the `SvdTraits` of `CGAL::Monge_via_jet_fitting`).
enum class Jet_fitting_solver
{
  /// Eigen's complete orthogonal decomposition: the same minimum-norm solution
  /// as the SVD, about 3 times faster on jet-fitting systems (the default).
  COMPLETE_ORTHOGONAL_DECOMPOSITION,
  /// `CGAL::Eigen_svd` (Jacobi SVD), CGAL's default.
  SVD
};

/*!
  \ingroup PkgFlowRepRef
  Options of `compute_principal_curvatures()`.
*/
struct Principal_curvature_options
{
  /// Type `std::size_t`, default 4: degree d of the fitted jet (bivariate
  /// polynomial height function), at least `monge_degree`. A degree-d fit has
  /// (d+1)(d+2)/2 coefficients (15 for d = 4) and needs at least that many points.
  std::size_t jet_degree = 4;
  /// Type `std::size_t`, default 4: degree of the Monge form extracted from the
  /// jet, from 2 to min(4, `jet_degree`). Ridges need at least 3 (the
  /// extremalities b0, b3); 4 also gives P1, P2 (used by `CGAL::Ridge_order_4` only).
  std::size_t monge_degree = 4;
  /// Type `std::size_t`, default 0: minimum number of neighbours (the vertex
  /// itself not counted) gathered for each fit; 0 means "the number of jet
  /// coefficients", i.e. 15 for degree 4. Whole rings are always taken.
  std::size_t min_neighbours = 0;
  /// Type `std::size_t`, default 1: minimum number of face rings (a ring is
  /// every vertex sharing a face with the previous ring).
  std::size_t min_rings = 1;
  /// Type `std::size_t`, default 8: rings stop growing here even if
  /// `min_neighbours` is not reached (the vertex is then invalid if the fit is impossible).
  std::size_t max_rings = 8;
  /// Type `unsigned`, default 0: number of threads for the per-vertex fits; 0
  /// means all cores (`std::thread::hardware_concurrency()`, 2 if that is
  /// unknown), as for every parallel stage of the package. The result does not
  /// depend on it: every vertex's fit is independent and deterministic.
  unsigned threads = 0;
  /// Type `Jet_fitting_solver`, default `COMPLETE_ORTHOGONAL_DECOMPOSITION`:
  /// the least-squares solver of the fit.
  Jet_fitting_solver solver = Jet_fitting_solver::COMPLETE_ORTHOGONAL_DECOMPOSITION;
};

/// \ingroup PkgFlowRepRef
/// `true` if `a` and `b` give the same fit on every mesh: all their fields are
/// equal but `threads`, which does not change the result. A caller that has
/// the curvatures of one may hand them where the other is asked for.
inline bool same_jet_fit(const Principal_curvature_options& a, const Principal_curvature_options& b)
{
  return a.jet_degree == b.jet_degree && a.monge_degree == b.monge_degree && a.min_neighbours == b.min_neighbours &&
         a.min_rings == b.min_rings && a.max_rings == b.max_rings && a.solver == b.solver;
}

/*!
  \ingroup PkgFlowRepRef

  Per-vertex differential quantities of a surface mesh, as fitted by
  `compute_principal_curvatures()`, stored in vectors indexed by the mesh's
  vertex index and exposed as read-only property maps.

  Sign convention (CGAL's Monge form): the normal `n` is the vertex normal of
  `Mesh_context` (outward on a consistently oriented closed mesh); a curvature
  is positive where the surface bends towards `n`, so a convex region with
  outward normals has `k1 >= k2` both negative. `k1 >= k2` always; `d1` is the
  direction of `k1` ("maximal" principal direction), `d2` that of `k2`, and
  `(d1, d2, n)` is a direct orthonormal frame.

  `b0` and `b3` are the extremalities (the derivatives of `k1` along `d1` and of
  `k2` along `d2`, the third-order Monge coefficients), `P1` and `P2` the
  fourth-order quantities `3 b1^2 + (k1 - k2)(c0 - 3 k1^3)` and
  `3 b2^2 + (k2 - k1)(c4 - 3 k2^3)` that `CGAL::Ridge_approximation` reads
  (zero when the Monge degree is below 4).

  A vertex whose fit was impossible (too few neighbours in its component, or
  a degenerate neighbourhood) is *invalid*: its curvatures and coefficients are
  0 and `d1`, `d2` an arbitrary tangent frame.
*/
template <class PolygonMesh, class GeomTraits>
class Principal_curvatures
{
  using GT = boost::graph_traits<PolygonMesh>;

public:
  /// \name Types
  /// @{

  /// The number type of the kernel.
  using FT = typename GeomTraits::FT;
  /// The vector type of the kernel.
  using Vector_3 = typename GeomTraits::Vector_3;
  /// The vertex type of the mesh.
  using vertex_descriptor = typename GT::vertex_descriptor;
  /// The vertex index map the values are indexed by.
  using Vertex_index_map = typename CGAL::GetInitializedVertexIndexMap<PolygonMesh>::const_type;
  /// Read-only property map from vertices to a scalar quantity.
  using Scalar_map = boost::iterator_property_map<typename std::vector<FT>::const_iterator,
                                                  Vertex_index_map, FT, const FT&>;
  /// Read-only property map from vertices to a vector quantity.
  using Vector_map = boost::iterator_property_map<typename std::vector<Vector_3>::const_iterator,
                                                  Vertex_index_map, Vector_3, const Vector_3&>;
  /// @}

  /// All `nv` vertices invalid (zero values), indexed by `vim`.
  Principal_curvatures(Vertex_index_map vim, std::size_t nv)
      : m_vim(vim), m_k1(nv, FT(0)), m_k2(nv, FT(0)), m_b0(nv, FT(0)), m_b3(nv, FT(0)),
        m_P1(nv, FT(0)), m_P2(nv, FT(0)), m_d1(nv, Vector_3(1, 0, 0)), m_d2(nv, Vector_3(0, 1, 0)),
        m_normal(nv, Vector_3(0, 0, 1)), m_valid(nv, 0)
  {}

  /// Number of vertices.
  std::size_t size() const { return m_k1.size(); }
  /// The index of `v` in the value vectors.
  std::size_t index(vertex_descriptor v) const { return get(m_vim, v); }

  /// \name Per-vertex access
  /// @{

  /// Maximal principal curvature (unit 1/length).
  FT k1(vertex_descriptor v) const { return m_k1[index(v)]; }
  /// Minimal principal curvature (unit 1/length), `k2 <= k1`.
  FT k2(vertex_descriptor v) const { return m_k2[index(v)]; }
  /// Extremality of `k1`: its derivative along `d1` (third-order Monge coefficient b0).
  FT b0(vertex_descriptor v) const { return m_b0[index(v)]; }
  /// Extremality of `k2`: its derivative along `d2` (third-order Monge coefficient b3).
  FT b3(vertex_descriptor v) const { return m_b3[index(v)]; }
  /// Fourth-order quantity P1 = 3 b1² + (k1 − k2)(c0 − 3 k1³) of Ridges_3.
  FT P1(vertex_descriptor v) const { return m_P1[index(v)]; }
  /// Fourth-order quantity P2 = 3 b2² + (k2 − k1)(c4 − 3 k2³) of Ridges_3.
  FT P2(vertex_descriptor v) const { return m_P2[index(v)]; }
  /// Unit direction of `k1` (tangent).
  const Vector_3& d1(vertex_descriptor v) const { return m_d1[index(v)]; }
  /// Unit direction of `k2`; `(d1, d2, normal)` is direct.
  const Vector_3& d2(vertex_descriptor v) const { return m_d2[index(v)]; }
  /// Unit normal of the fitted Monge frame, oriented like the vertex normal.
  const Vector_3& normal(vertex_descriptor v) const { return m_normal[index(v)]; }
  /// `false` if the fit at `v` was impossible (values are then 0).
  bool is_valid(vertex_descriptor v) const { return m_valid[index(v)] != 0; }
  /// Number of vertices whose fit failed.
  std::size_t number_of_invalid_vertices() const
  {
    return std::size_t(std::count(m_valid.begin(), m_valid.end(), 0));
  }
  /// @}

  /// \name Property maps
  /// The maps read this object's storage: it must outlive them.
  /// @{
  Scalar_map k1_map() const { return Scalar_map(m_k1.cbegin(), m_vim); } ///< map of `k1()`
  Scalar_map k2_map() const { return Scalar_map(m_k2.cbegin(), m_vim); } ///< map of `k2()`
  Scalar_map b0_map() const { return Scalar_map(m_b0.cbegin(), m_vim); } ///< map of `b0()`
  Scalar_map b3_map() const { return Scalar_map(m_b3.cbegin(), m_vim); } ///< map of `b3()`
  Scalar_map P1_map() const { return Scalar_map(m_P1.cbegin(), m_vim); } ///< map of `P1()`
  Scalar_map P2_map() const { return Scalar_map(m_P2.cbegin(), m_vim); } ///< map of `P2()`
  Vector_map d1_map() const { return Vector_map(m_d1.cbegin(), m_vim); } ///< map of `d1()`
  Vector_map d2_map() const { return Vector_map(m_d2.cbegin(), m_vim); } ///< map of `d2()`
  Vector_map normal_map() const { return Vector_map(m_normal.cbegin(), m_vim); } ///< map of `normal()`
  /// @}

  /// \name Storage by vertex index (for code that works on indices)
  /// @{
  const std::vector<FT>& k1_values() const { return m_k1; }             ///< `k1` by vertex index
  const std::vector<FT>& k2_values() const { return m_k2; }             ///< `k2` by vertex index
  const std::vector<FT>& b0_values() const { return m_b0; }             ///< `b0` by vertex index
  const std::vector<FT>& b3_values() const { return m_b3; }             ///< `b3` by vertex index
  const std::vector<FT>& P1_values() const { return m_P1; }             ///< `P1` by vertex index
  const std::vector<FT>& P2_values() const { return m_P2; }             ///< `P2` by vertex index
  const std::vector<Vector_3>& d1_values() const { return m_d1; }       ///< `d1` by vertex index
  const std::vector<Vector_3>& d2_values() const { return m_d2; }       ///< `d2` by vertex index
  const std::vector<Vector_3>& normal_values() const { return m_normal; } ///< `normal` by vertex index
  /// @}

  /// Sets the values of the vertex of index `i` (used by the fitting code).
  void set(std::size_t i, FT k1, FT k2, FT b0, FT b3, FT P1, FT P2, const Vector_3& d1,
           const Vector_3& d2, const Vector_3& n)
  {
    m_k1[i] = k1; m_k2[i] = k2; m_b0[i] = b0; m_b3[i] = b3; m_P1[i] = P1; m_P2[i] = P2;
    m_d1[i] = d1; m_d2[i] = d2; m_normal[i] = n; m_valid[i] = 1;
  }

private:
  Vertex_index_map m_vim;
  std::vector<FT> m_k1, m_k2, m_b0, m_b3, m_P1, m_P2;
  std::vector<Vector_3> m_d1, m_d2, m_normal;
  std::vector<unsigned char> m_valid;
};

namespace internal {

// A model of CGAL's `SvdTraits` solving the least-squares system by a complete
// orthogonal decomposition (minimum-norm solution, like the SVD, at a third of
// the cost). The returned condition number is estimated from the diagonal of
// the pivoted triangular factor.
struct Eigen_cod_solver
{
  using FT = double;
  using Vector = CGAL::Eigen_vector<FT>;
  using Matrix = CGAL::Eigen_matrix<FT>;

  static FT solve(const Matrix& M, Vector& B)
  {
    const Eigen::CompleteOrthogonalDecomposition<Matrix::EigenType> cod(M.eigen_object());
    B.eigen_object() = cod.solve(Vector::EigenType(B.eigen_object()));
    const auto d = cod.matrixQTZ().diagonal().cwiseAbs();
    const FT lo = d.minCoeff();
    return lo > 0 ? d.maxCoeff() / lo : std::numeric_limits<FT>::infinity();
  }
};

// `CGAL::Monge_via_jet_fitting` with two steps done differently: the
// least-squares matrix of the fit (entries x^(k-i) y^i / ((k-i)! i! h^k), h the
// preconditioning) is filled from running products of x, y and h, where CGAL's
// `fill_matrix()` calls `std::pow(double, int)`, a libm `pow`, three times per
// entry (15% of the whole pipeline's CPU time at 30K faces, doc/benchmarks.md);
// and the Monge basis (monge_basis()) is CGAL's `compute_Monge_basis()` with
// its 2 x 2 matrices in plain doubles instead of heap-allocated
// `Linear_algebraCd` matrices, the same operations in the same order, so the
// same bits. The other steps (PCA, solve, Monge coefficients) are CGAL's own,
// called in CGAL's order through the protected interface.
template <class SvdTraits>
class Jet_fitter : public CGAL::Monge_via_jet_fitting<CGAL::Simple_cartesian<double>,
                                                      CGAL::Simple_cartesian<double>, SvdTraits>
{
  using Base = CGAL::Monge_via_jet_fitting<CGAL::Simple_cartesian<double>, CGAL::Simple_cartesian<double>,
                                           SvdTraits>;
  using typename Base::Aff_transformation;
  using typename Base::FT;
  using typename Base::LAMatrix;
  using typename Base::LAVector;
  using typename Base::Point_3;

public:
  using typename Base::Monge_form;

  /// For the tests: CGAL's own `compute_Monge_basis()` instead of monge_basis()'s.
  bool cgal_monge_basis = false;

  /// Same contract as `CGAL::Monge_via_jet_fitting::operator()`.
  template <class InputIterator>
  Monge_form operator()(InputIterator begin, InputIterator end, std::size_t d, std::size_t dprime)
  {
    CGAL_precondition(d >= 1 && dprime >= 1 && dprime <= 4 && dprime <= d);
    this->deg = static_cast<int>(d);
    this->deg_monge = static_cast<int>(dprime);
    this->nb_d_jet_coeff = static_cast<int>((d + 1) * (d + 2) / 2);
    this->nb_input_pts = static_cast<int>(end - begin);
    CGAL_precondition(this->nb_input_pts >= this->nb_d_jet_coeff);
    Monge_form monge_form;
    monge_form.set_up(dprime);
    LAMatrix M(this->nb_input_pts, this->nb_d_jet_coeff);
    LAVector Z(this->nb_input_pts);
    this->compute_PCA(begin, end);
    fill_matrix(begin, end, d, M, Z);
    this->solve_linear_system(M, Z);
    monge_basis(Z.vector(), monge_form);
    if(dprime >= 3)
      this->compute_Monge_coefficients(Z.vector(), dprime, monge_form);
    return monge_form;
  }

private:
  // CGAL's fill_matrix(): origin at the first point, coordinates in the PCA
  // basis, preconditioning h = mean of |x| + |y| over 2; then the same entries.
  template <class InputIterator>
  void fill_matrix(InputIterator begin, InputIterator end, std::size_t d, LAMatrix& M, LAVector& Z)
  {
    const Point_3 p0 = this->D2L_converter(*begin);
    this->translate_p0 = Aff_transformation(CGAL::TRANSLATION, Point_3(0., 0., 0.) - p0);
    const Aff_transformation to_fitting = this->change_world2fitting * this->translate_p0;
    m_points.clear();
    for(InputIterator it = begin; it != end; ++it)
      m_points.push_back(to_fitting(this->D2L_converter(*it)));
    FT h = 0.;
    for(const Point_3& p : m_points)
      h += CGAL::abs(p.x()) + CGAL::abs(p.y());
    h /= 2 * this->nb_input_pts;
    this->preconditionning = h;
    m_xp.assign(d + 1, 1.);
    m_yp.assign(d + 1, 1.);
    m_hp.assign(d + 1, 1.);
    for(std::size_t k = 1; k <= d; ++k)
      m_hp[k] = m_hp[k - 1] * h;
    // the denominator of column k (k + 1) / 2 + i, i! (k-i)! h^k, as CGAL forms
    // it (the factorials' product in unsigned, then times h^k), once per fit
    m_denominator.resize((d + 1) * (d + 2) / 2);
    for(std::size_t k = 0; k <= d; ++k)
      for(std::size_t i = 0; i <= k; ++i)
        m_denominator[k * (k + 1) / 2 + i] =
            CGAL::fact(static_cast<unsigned int>(i)) * CGAL::fact(static_cast<unsigned int>(k - i)) * m_hp[k];
    for(std::size_t row = 0; row < m_points.size(); ++row) {
      const Point_3& p = m_points[row];
      Z.set(row, p.z());
      for(std::size_t k = 1; k <= d; ++k) {
        m_xp[k] = m_xp[k - 1] * p.x();
        m_yp[k] = m_yp[k - 1] * p.y();
      }
      for(std::size_t k = 0; k <= d; ++k)
        for(std::size_t i = 0; i <= k; ++i)
          M.set(row, k * (k + 1) / 2 + i, m_xp[k - i] * m_yp[i] / m_denominator[k * (k + 1) / 2 + i]);
    }
  }

  // CGAL 5.5's compute_Monge_basis() for deg_monge >= 2 on a finite fit (any
  // other case goes to CGAL's): the Weingarten map in the orthonormal basis
  // (Y, Z) of the tangent plane, inv(C) W C with C the change from (Xu, Xv) to
  // (Y, Z), its eigenvectors the principal directions. C = [c00 c01; 0 c11] is
  // upper triangular with c00, c11 != 0, so Linear_algebraCd::inverse()'s
  // Gaussian elimination takes c00 and then c11 - c01 x 0 / c00 as pivots
  // without a swap and returns D = 1; every entry below is computed by the
  // operations CGAL's Matrix_ makes, in its order (a product entry sums from
  // 0, l = 0 first). The change of frame back to the world is inverted once,
  // not four times (the same transformation each time).
  void monge_basis(const FT* A, Monge_form& monge_form)
  {
    if(cgal_monge_basis || this->deg_monge < 2 || !std::isfinite(A[1]) || !std::isfinite(A[2])) {
      this->compute_Monge_basis(A, monge_form);
      return;
    }
    const Point_3 orig_monge(0., 0., A[0]);
    using Vector_3 = typename Base::Vector_3;
    const Vector_3 Xu(1., 0., A[1]), Xv(0., 1., A[2]);
    Vector_3 normal(-A[1], -A[2], 1.);
    const FT norm2 = normal * normal;
    normal = normal / this->Lsqrt(norm2);
    const FT e = 1 + A[1] * A[1], f = A[1] * A[2], g = 1 + A[2] * A[2], l = A[3], m = A[4], n = A[5];
    FT W[2][2];
    W[0][0] = (g * l - f * m) / (this->Lsqrt(norm2) * norm2);
    W[0][1] = (g * m - f * n) / (this->Lsqrt(norm2) * norm2);
    W[1][0] = (e * m - f * l) / (this->Lsqrt(norm2) * norm2);
    W[1][1] = (e * n - f * m) / (this->Lsqrt(norm2) * norm2);
    const FT normXu = this->Lsqrt(Xu * Xu);
    const Vector_3 Y = Xu / normXu;
    const FT XudotXv = Xu * Xv;
    Vector_3 Z = Xv - XudotXv * Xu / (normXu * normXu);
    const FT normZ = this->Lsqrt(Z * Z);
    Z = Z / normZ;
    FT C[2][2];
    C[0][0] = 1 / normXu;
    C[0][1] = -XudotXv / (normXu * normXu * normZ);
    C[1][0] = 0;
    C[1][1] = 1 / normZ;
    if(C[0][0] == FT(0) || !std::isfinite(C[0][1]) || !(C[1][1] != FT(0))) {
      this->compute_Monge_basis(A, monge_form);
      return;
    }
    // Gaussian_elimination(): L C = U
    const FT temp = C[1][0] / C[0][0];
    const FT L10 = FT(0) - FT(1) * temp, L11 = FT(1) - FT(0) * temp;
    const FT U00 = C[0][0], U01 = C[0][1], U11 = C[1][1] - C[0][1] * temp;
    if(!(U11 != FT(0))) {
      this->compute_Monge_basis(A, monge_form);
      return;
    }
    // Triangular_left_inverse(U), then times L
    FT Ui[2][2] = {{FT(0), FT(0)}, {FT(0), FT(0)}};
    Ui[1][1] = FT(1) / U11;
    Ui[0][0] = FT(1) / U00;
    Ui[0][1] -= Ui[0][0] * U01;
    Ui[0][1] /= U11;
    const FT Lm[2][2] = {{FT(1), FT(0)}, {L10, L11}};
    auto product = [](const FT (&P)[2][2], const FT (&Q)[2][2], FT (&R)[2][2]) {
      for(int i = 0; i < 2; ++i)
        for(int j = 0; j < 2; ++j) {
          R[i][j] = FT(0);
          for(int k = 0; k < 2; ++k)
            R[i][j] += P[i][k] * Q[k][j];
        }
    };
    FT inv[2][2], scaled[2][2], IW[2][2], weingarten[2][2];
    product(Ui, Lm, inv);
    for(int i = 0; i < 2; ++i) // inv * (1 / det), det = 1
      for(int j = 0; j < 2; ++j)
        scaled[i][j] = inv[i][j] * (FT(1) / FT(1));
    product(scaled, W, IW);
    product(IW, C, weingarten);

    std::array<FT, 3> Wd = {{weingarten[0][0], weingarten[1][0], weingarten[1][1]}};
    std::array<FT, 2> eval = {{0., 0.}};
    std::array<FT, 4> evec = {{0., 0., 0., 0.}};
    CGAL::Default_diagonalize_traits<FT, 2>::diagonalize_selfadjoint_covariance_matrix(Wd, eval, evec);
    Vector_3 d_max = evec[2] * Y + evec[3] * Z, d_min = evec[0] * Y + evec[1] * Z;
    this->switch_to_direct_orientation(d_max, d_min, normal);
    const Aff_transformation change_basis(d_max[0], d_max[1], d_max[2], d_min[0], d_min[1], d_min[2], normal[0],
                                          normal[1], normal[2]);
    this->change_fitting2monge = change_basis;
    const Aff_transformation to_world = this->change_world2fitting.inverse();
    monge_form.origin() = this->L2D_converter((this->translate_p0.inverse() * to_world)(orig_monge));
    monge_form.maximal_principal_direction() = this->L2D_converter(to_world(d_max));
    monge_form.minimal_principal_direction() = this->L2D_converter(to_world(d_min));
    monge_form.normal_direction() = this->L2D_converter(to_world(normal));
    monge_form.coefficients()[0] = typename Base::L2D_NTconverter()(eval[1]);
    monge_form.coefficients()[1] = typename Base::L2D_NTconverter()(eval[0]);
  }

  std::vector<Point_3> m_points; // scratch, reused between fits
  std::vector<FT> m_xp, m_yp, m_hp, m_denominator;
};

// Fits the jets of the vertices handed out by `next` (shared counter) and
// stores them in `out`. Everything a fit reads is in plain vectors.
template <class SvdTraits, class Result>
void fit_jets_worker(const std::vector<CGAL::Simple_cartesian<double>::Point_3>& points,
                     const std::vector<CGAL::Simple_cartesian<double>::Vector_3>& normals,
                     const Face_adjacency& adj, const Principal_curvature_options& opt,
                     std::size_t min_neighbours, std::atomic<std::size_t>& next, Result& out)
{
  using SC = CGAL::Simple_cartesian<double>;
  using Fitter = Jet_fitter<SvdTraits>;
  using FT = typename Result::FT;
  using Vector_3 = typename Result::Vector_3;
  const std::size_t nv = points.size();
  const std::size_t n_coeffs = (opt.jet_degree + 1) * (opt.jet_degree + 2) / 2;
  const std::size_t block = 64;

  Ring_collector collector(adj);
  std::vector<std::size_t> ring;
  std::vector<SC::Point_3> fit_points;
  Fitter fitter;
  auto to_vector = [](const SC::Vector_3& v) { return Vector_3(FT(v.x()), FT(v.y()), FT(v.z())); };

  for(;;) {
    const std::size_t first = next.fetch_add(block);
    if(first >= nv)
      return;
    const std::size_t last = (std::min)(nv, first + block);
    for(std::size_t i = first; i < last; ++i) {
      collector.collect(i, min_neighbours, opt.min_rings, opt.max_rings, ring);
      if(ring.size() < n_coeffs || ring.size() < 2)
        continue; // least-squares system not solvable: invalid vertex
      fit_points.clear();
      for(std::size_t j : ring) // the first point is the origin of the fit
        fit_points.push_back(points[j]);
      typename Fitter::Monge_form monge =
          fitter(fit_points.begin(), fit_points.end(), opt.jet_degree, opt.monge_degree);
      if(normals[i] != CGAL::NULL_VECTOR)
        monge.comply_wrt_given_normal(normals[i]);
      const std::vector<double>& c = monge.coefficients();
      const double k1 = c[0], k2 = c[1];
      const double b0 = c.size() >= 6 ? c[2] : 0., b3 = c.size() >= 6 ? c[5] : 0.;
      double P1 = 0., P2 = 0.;
      if(c.size() >= 11) {
        P1 = 3 * c[3] * c[3] + (k1 - k2) * (c[6] - 3 * k1 * k1 * k1);  // 3 b1^2 + (k1-k2)(c0-3k1^3)
        P2 = 3 * c[4] * c[4] + (k2 - k1) * (c[10] - 3 * k2 * k2 * k2); // 3 b2^2 + (k2-k1)(c4-3k2^3)
      }
      const SC::Vector_3 d1 = monge.maximal_principal_direction(), d2 = monge.minimal_principal_direction(),
                         n = monge.normal_direction();
      const bool finite = std::isfinite(k1) && std::isfinite(k2) && std::isfinite(b0) && std::isfinite(b3) &&
                          std::isfinite(P1) && std::isfinite(P2) && std::isfinite(d1.squared_length()) &&
                          std::isfinite(d2.squared_length()) && std::isfinite(n.squared_length()) &&
                          d1.squared_length() > 0.5;
      if(!finite)
        continue;
      out.set(i, FT(k1), FT(k2), FT(b0), FT(b3), FT(P1), FT(P2), to_vector(d1), to_vector(d2), to_vector(n));
    }
  }
}

} // namespace internal

/*!
  \ingroup PkgFlowRepRef

  Fits a degree-`options.jet_degree` jet at every vertex of `ctx.mesh()` with
  `CGAL::Monge_via_jet_fitting` on its face rings (vertex first, then whole
  rings of vertices sharing a face, grown until at least
  `options.min_neighbours` neighbours — 15 for degree 4 — are gathered; on a
  regular quad grid that is two rings, 24 neighbours, three at the border),
  extracts the Monge form of degree `options.monge_degree` and orients it by
  the vertex normal of `ctx` (thesis §7.1.1; doc/design_decisions.md, "Trim
  curves").

  The fits run on `options.threads` threads; the result is identical for every
  thread count.

  \throws std::invalid_argument if the degrees are out of range
          (need `2 <= monge_degree <= 4` and `monge_degree <= jet_degree`).
*/
template <class PolygonMesh, class VertexPointMap, class GeomTraits>
Principal_curvatures<PolygonMesh, typename Mesh_context<PolygonMesh, VertexPointMap, GeomTraits>::Geom_traits>
compute_principal_curvatures(const Mesh_context<PolygonMesh, VertexPointMap, GeomTraits>& ctx,
                             const Principal_curvature_options& options = Principal_curvature_options())
{
  using Context = Mesh_context<PolygonMesh, VertexPointMap, GeomTraits>;
  using Result = Principal_curvatures<PolygonMesh, typename Context::Geom_traits>;
  using SC = CGAL::Simple_cartesian<double>;

  if(options.monge_degree < 2 || options.monge_degree > 4 || options.jet_degree < options.monge_degree)
    throw std::invalid_argument("compute_principal_curvatures: need 2 <= monge_degree <= min(4, jet_degree)");

  const PolygonMesh& pm = ctx.mesh();
  const std::size_t nv = ctx.number_of_vertices();
  Result result(CGAL::get_initialized_vertex_index_map(pm), nv);

  // Everything the threads read goes into plain vectors first.
  std::vector<SC::Point_3> points(nv, SC::Point_3(0, 0, 0));
  std::vector<SC::Vector_3> normals(nv, SC::Vector_3(0, 0, 0));
  for(auto v : vertices(pm)) {
    const auto& p = ctx.point(v);
    const auto& n = ctx.vertex_normal(v);
    points[ctx.index(v)] = SC::Point_3(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
    normals[ctx.index(v)] = SC::Vector_3(CGAL::to_double(n.x()), CGAL::to_double(n.y()), CGAL::to_double(n.z()));
  }
  const internal::Face_adjacency adj =
      internal::Face_adjacency::build(pm, nv, [&ctx](typename Context::vertex_descriptor v) { return ctx.index(v); });

  const std::size_t n_coeffs = (options.jet_degree + 1) * (options.jet_degree + 2) / 2;
  const std::size_t min_neighbours = options.min_neighbours > 0 ? options.min_neighbours : n_coeffs;

  const unsigned n_threads =
      static_cast<unsigned>((std::min<std::size_t>)(internal::resolve_thread_count(options.threads), (nv + 63) / 64 + 1));
  std::atomic<std::size_t> next(0);
  auto work = [&]() {
    if(options.solver == Jet_fitting_solver::SVD)
      internal::fit_jets_worker<CGAL::Eigen_svd>(points, normals, adj, options, min_neighbours, next, result);
    else
      internal::fit_jets_worker<internal::Eigen_cod_solver>(points, normals, adj, options, min_neighbours, next, result);
  };
  if(n_threads <= 1) {
    work();
    return result;
  }
  // every thread of the pool takes vertices from `next` until none is left; the
  // first exception is rethrown here
  internal::Worker_pool pool(n_threads);
  pool.parallel_for(pool.size(), [&](std::size_t) {
    try {
      work();
    } catch(...) {
      next.store(nv); // stop the others early
      throw;
    }
  });
  return result;
}

/*!
  \ingroup PkgFlowRepRef
  Same as above, building the `Mesh_context` of `pm` first.

  \cgalNamedParamsBegin
    \cgalParamNBegin{vertex_point_map}
      \cgalParamDescription{a property map associating points to the vertices of `pm`}
      \cgalParamDefault{`boost::get(CGAL::vertex_point, pm)`}
    \cgalParamNEnd
    \cgalParamNBegin{geom_traits}
      \cgalParamDescription{an instance of a geometric traits class (a kernel)}
      \cgalParamDefault{the kernel of the point type}
    \cgalParamNEnd
  \cgalNamedParamsEnd
*/
template <class PolygonMesh, class NamedParameters = parameters::Default_named_parameters>
auto compute_principal_curvatures(const PolygonMesh& pm,
                                  const Principal_curvature_options& options = Principal_curvature_options(),
                                  const NamedParameters& np = parameters::default_values())
{
  using VPM = typename CGAL::GetVertexPointMap<PolygonMesh, NamedParameters>::const_type;
  using GT = typename CGAL::GetGeomTraits<PolygonMesh, NamedParameters>::type;
  using parameters::choose_parameter;
  using parameters::get_parameter;
  const VPM vpm = choose_parameter(get_parameter(np, internal_np::vertex_point), get_const_property_map(vertex_point, pm));
  const GT gt = choose_parameter<GT>(get_parameter(np, internal_np::geom_traits));
  const Mesh_context<PolygonMesh, VPM, GT> ctx(pm, vpm, gt);
  return compute_principal_curvatures(ctx, options);
}

} // namespace FlowRep
} // namespace CGAL

#endif // CGAL_FLOWREP_COMPUTE_PRINCIPAL_CURVATURES_H
