// Eigen's dense decompositions for the geometry area.
//
// GCC 12 reports -Wmaybe-uninitialized inside Eigen 3.4's blocked
// Householder product, which fixed-size QR / Hessenberg instantiate but
// never execute below 48 reflectors (ours have at most 10). The warning is
// silenced for Eigen's own lines only: include this before any other header
// that pulls in Eigen, so that Eigen's headers are first seen here.
#pragma once

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <Eigen/QR>
#include <Eigen/SVD>
#pragma GCC diagnostic pop
