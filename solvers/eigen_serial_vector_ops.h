#pragma once
// Faster operations for a serial N_Vector (NVECTOR_SERIAL), bit for bit those
// of SUNDIALS.
//
// Why: the Debian 12 SUNDIALS 6.4 libraries are compiled without
// optimisation: every element of N_VLinearSum_Serial goes through the stack.
// CVODE calls the vector operations q(q+1)/2 times per step in its predictor
// (N_VLinearSum, z = x + y with z == x), in the corrector and error test
// (N_VLinearSum, N_VScale, N_VWrmsNorm), in the Nordsieck updates
// (N_VScaleAddMulti, N_VScaleVectorArray) and for every interpolated output
// row and root-finding point (CVodeGetDky: N_VLinearCombination of q+1
// vectors), so they are a large part of a run (docs/performance.md, Vector
// operations).
//
// What: use_eigen_serial_vector_ops(v) replaces these operations of v:
//   elementwise  linearsum, const, prod, div, scale, abs, inv, addconst, with
//                Eigen array maps (vectorised, no aliasing checks needed: an
//                output is only ever the same vector as an input, never a
//                shifted one);
//   reductions   dotprod, maxnorm, wrmsnorm, wrmsnormmask, min, wl2norm,
//                l1norm and their "local" variants (wsqrsumlocal, ...), with
//                plain loops that add in SUNDIALS' order, element 0 first
//                (the compiler may not reorder a floating-point sum);
//   fused        linearcombination and scaleaddmulti, when v has none
//                (SUNDIALS' default for serial vectors), as the loops over
//                scale and linearsum that SUNDIALS' generic N_VLinearCombination
//                and N_VScaleAddMulti run without them.
// Each replacement follows SUNDIALS' special cases exactly (which of the
// forms x + y, x - y, a x + y, a x - y, c (x + y), c (x - y), a x + b y, the
// in-place y += a x a linear sum takes, and the same for scale), so each
// element is computed by the same floating-point operations in the same
// order; the file is compiled with -ffp-contract=off so that no a x + y
// becomes a fused multiply-add on targets that have one (the test passes
// built for generic x86-64 and with -march=native, AVX2 and FMA). Aliasing
// behaves as SUNDIALS': z may be x or y (or any X[i] in linearcombination).
// Not specified, by SUNDIALS or here: which NaN comes out where two NaNs meet
// in one addition (a sum of squares with two NaN terms); it is NaN in both.
//
// The operations are installed on v's ops table. N_VClone/N_VCloneEmpty of a
// serial vector copy that table (N_VCopyOps), so every clone carries them:
// CVODE clones its y0 for all its internal vectors (zn, ewt, acor, tempv,
// ftemp, ...), and its Newton solver clones them in turn. A vector the caller
// makes separately needs the call itself: N_VLinearCombination dispatches on
// its output, so CVodeGetDky's dky decides which operations interpolate.
// Operations not listed (compare, invtest, constrmask, minquotient, the
// vector-array operations, which loop over the replaced ones) stay SUNDIALS'.

#include <sundials/sundials_nvector.h>

namespace rlvsim {

/// Installs the operations above on a serial vector; false (and nothing
/// changed) if v is null or not a SUNDIALS_NVEC_SERIAL.
bool use_eigen_serial_vector_ops(N_Vector v);

}  // namespace rlvsim
