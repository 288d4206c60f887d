#pragma once
// Discrete Reynolds equation on one grid and its relaxation (Venner & Lubrecht 2000, ch. 8-9):
// Gauss-Seidel where the Poiseuille term dominates, distributive Jacobi where the wedge (with the
// elastic deformation) dominates, chosen point by point from the coefficient ratio; cavitation by
// projection P >= 0.
#include "tribodyn/ehl/grid.hpp"

namespace tribodyn::ehl {

/// Upwind weights of the wedge term d(rho H)/dX at column i: (c0, c1, c2) on i, i-1, i-2 (second order
/// from i = 2 on when order >= 2, first order otherwise).
inline void wedge_weights(int i, int order, double& c0, double& c1, double& c2) {
    if (order >= 2 && i >= 2) {
        c0 = 1.5; c1 = -2.0; c2 = 0.5;
    } else {
        c0 = 1.0; c1 = -1.0; c2 = 0.0;
    }
}

/// Poiseuille face coefficients eps at the west, east, south and north half points of node k (averages).
inline void face_coefficients(const Level& L, std::size_t k, double& ew, double& ee, double& es, double& en) {
    const double e = L.eps[k];
    ew = 0.5 * (e + L.eps[k - 1]);
    ee = 0.5 * (e + L.eps[k + 1]);
    es = 0.5 * (e + L.eps[k - L.nx]);
    en = 0.5 * (e + L.eps[k + L.nx]);
}

/// Discrete wedge term at an interior node: wedge_factor d(rho H)/dX (upwind) + squeeze rho H.
double wedge_term(const Level& L, int i, int j, int order);

/// Computes W = K P, H = H00 + Hgeo + kappa W, and the rheology fields rho, eta, eps from P.
void update_film_and_coefficients(Level& L, const Scales& sc, const Fluid& fluid);

/// Recomputes only rho, eta, eps from the current P and H.
void update_coefficients(Level& L, const Scales& sc, const Fluid& fluid);

/// Discrete operator value L(P)_ij (Poiseuille minus wedge) at an interior node.
double reynolds_operator(const Level& L, int i, int j, int wedge_order);

/// Row j of the residual field r = f - L(P) into r[0 .. nx) (zero on the boundary and where P <= 0: cavitated).
void residual_row(const Level& L, int j, int wedge_order, double* r);

/// RMS natural residual of the cavitation complementarity problem over the interior nodes that are
/// pressurised or would be by a Gauss-Seidel step: r where that step keeps P > 0, the scaled P where it would
/// take P below zero (so nodes flipping at the cavitation boundary do not dominate the norm).
double residual_norm(const Level& L, int wedge_order, double kappa);

/// One relaxation sweep; H is recomputed at its end. Returns the number of Jacobi points.
int relax(Level& L, const Scales& sc, const Fluid& fluid, const SolverOptions& opt);

}  // namespace tribodyn::ehl
