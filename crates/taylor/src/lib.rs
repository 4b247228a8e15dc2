//! Truncated Taylor series of arbitrary fixed order as a num-dual number type.
//!
//! [`Taylor<N>`] holds `c[0] + c[1] t + ... + c[N-1] t^(N-1)`; all arithmetic is truncated at order
//! `N-1`. It implements [`num_dual::DualNum`] with `Primitive = f64` and is `Copy`, so the crate's
//! generic code (`fn f<D: Number>(x: D) -> D`) runs on it unchanged: evaluating `f` at
//! [`Taylor::variable(x0)`](Taylor::variable) gives the Taylor coefficients `f^(k)(x0) / k!` for
//! `k < N`. num-dual's own machinery works on it too: `implicit_derivative` with `Taylor<N>` as
//! the dual type gives the Taylor series of an implicitly defined function (`N-1` Newton steps).
//!
//! The elementary functions use the standard recurrences for power series (Hairer, Norsett and
//! Wanner, *Solving ODEs I*, §I.8; Griewank and Walther, *Evaluating Derivatives*, ch. 13): each
//! costs `O(N^2)` flops, on fixed arrays, without allocation. Notation in the comments: `a` is the
//! argument series, `a_k` its coefficients, `a'` its derivative in `t`, and the result is `f`. A
//! function is integrated from its derivative ("`f' = g`") as `f_k = g_(k-1) / k`, `f_0` from the
//! `f64` function of `a_0`.
//!
//! Conventions taken from num-dual's own types: comparisons (`PartialEq`, `PartialOrd`) and
//! `is_zero`, `is_one`, `is_positive`, `abs`, `signum` look at the constant term `c[0]` only, so
//! branches in generic code follow the path the `f64` code takes. The constant term of every
//! elementary function is the `f64` function of `c[0]`, so it agrees with the `f64` code (the
//! spherical Bessel functions, summed from their series near 0, are the exception). A constant
//! term outside a function's domain (`ln(-1)`, `asin(2)`, ...) gives a series of NaN, as `f64`
//! gives NaN; no function panics.

use std::fmt;
use std::iter::{Product, Sum};
use std::ops::{
    Add, AddAssign, Div, DivAssign, Mul, MulAssign, Neg, Rem, RemAssign, Sub, SubAssign,
};

use num_dual::{DualNum, DualStruct, Mappable};
use num_traits::{FromPrimitive, Inv, Num, One, Signed, Zero};

/// A truncated Taylor series `c[0] + c[1] t + ... + c[N-1] t^(N-1)` (`N >= 1`) with arithmetic
/// truncated at order `N-1`; a [`DualNum`] whose coefficients are `f^(k)(x0) / k!`.
///
/// ```
/// use approx::assert_relative_eq;
/// use taylor::Taylor;
/// use num_dual::DualNum;
///
/// // Any function written generically over num-dual's numbers runs on Taylor series.
/// fn f<D: DualNum<Primitive = f64> + Copy>(x: D) -> D {
///     x.exp() * x.sin()
/// }
///
/// // exp(t) sin(t) = t + t^2 + t^3/3 - t^5/30 - t^6/90 - ...
/// let c = f(Taylor::<7>::variable(0.0)).coeffs();
/// let want = [0.0, 1.0, 1.0, 1.0 / 3.0, 0.0, -1.0 / 30.0, -1.0 / 90.0];
/// for k in 0..7 {
///     assert_relative_eq!(c[k], want[k], max_relative = 1e-15, epsilon = 1e-16);
/// }
///
/// // The k-th derivative is k! c[k].
/// let d = f(Taylor::<4>::variable(0.5)).derivatives();
/// let (s, co, e) = (0.5f64.sin(), 0.5f64.cos(), 0.5f64.exp());
/// assert_relative_eq!(d[3], 2.0 * e * (co - s), max_relative = 1e-14);
/// ```
#[derive(Clone, Copy, Debug)]
pub struct Taylor<const N: usize> {
    c: [f64; N],
}

impl<const N: usize> Taylor<N> {
    /// The series with coefficients `c` (`c[k]` multiplies `t^k`).
    #[inline]
    pub const fn new(c: [f64; N]) -> Self {
        const { assert!(N >= 1, "Taylor<N> needs N >= 1 coefficients") };
        Self { c }
    }

    /// The series of `t -> x0 + t`, i.e. `[x0, 1, 0, ...]`: the independent variable at `x0`.
    #[inline]
    pub const fn variable(x0: f64) -> Self {
        let mut c = [0.0; N];
        c[0] = x0;
        if N > 1 {
            c[1] = 1.0;
        }
        Self::new(c)
    }

    /// The constant series `[x, 0, 0, ...]`.
    #[inline]
    pub const fn constant(x: f64) -> Self {
        let mut c = [0.0; N];
        c[0] = x;
        Self::new(c)
    }

    /// The coefficients `c[k]` of `t^k` (for `f(variable(x0))`: `f^(k)(x0) / k!`).
    #[inline]
    pub const fn coeffs(&self) -> [f64; N] {
        self.c
    }

    /// The derivatives `k! c[k]` (for `f(variable(x0))`: `f^(k)(x0)`).
    #[inline]
    pub fn derivatives(&self) -> [f64; N] {
        let mut d = self.c;
        let mut fact = 1.0;
        for (k, dk) in d.iter_mut().enumerate().skip(1) {
            fact *= k as f64;
            *dk *= fact;
        }
        d
    }

    /// All coefficients NaN when the constant term is NaN (a constant term outside the domain).
    #[inline]
    fn checked(c: [f64; N]) -> Self {
        if c[0].is_nan() {
            Self::new([f64::NAN; N])
        } else {
            Self::new(c)
        }
    }

    /// Elementwise map of the coefficients.
    #[inline]
    fn map(self, f: impl Fn(f64) -> f64) -> Self {
        Self::new(self.c.map(f))
    }

    /// The series with the constant term replaced by `c0`.
    #[inline]
    fn with_c0(mut self, c0: f64) -> Self {
        self.c[0] = c0;
        self
    }
}

// ---------------------------------------------------------------------------------------------
// Kernels on coefficient arrays.
// ---------------------------------------------------------------------------------------------

/// `1/k` for `k < 64` (the recurrences divide by `k`; a table keeps divisions out of the loops).
const INV_K: [f64; 64] = {
    let mut t = [0.0; 64];
    let mut k = 1;
    while k < 64 {
        t[k] = 1.0 / k as f64;
        k += 1;
    }
    t
};

/// `1/k`.
#[inline]
fn inv(k: usize) -> f64 {
    if k < INV_K.len() {
        INV_K[k]
    } else {
        1.0 / k as f64
    }
}

/// `sum_i x[i] y[len-1-i]`: one term of a Cauchy product.
#[inline]
fn dot_rev(x: &[f64], y: &[f64]) -> f64 {
    let mut s = 0.0;
    for (a, b) in x.iter().zip(y.iter().rev()) {
        s += a * b;
    }
    s
}

/// Coefficientwise sum.
#[inline]
fn add_arr<const N: usize>(a: &[f64; N], b: &[f64; N]) -> [f64; N] {
    let mut h = *a;
    for (x, y) in h.iter_mut().zip(b) {
        *x += y;
    }
    h
}

/// Coefficientwise difference.
#[inline]
fn sub_arr<const N: usize>(a: &[f64; N], b: &[f64; N]) -> [f64; N] {
    let mut h = *a;
    for (x, y) in h.iter_mut().zip(b) {
        *x -= y;
    }
    h
}

/// Truncated Cauchy product: `h_k = sum_(j=0..k) a_j b_(k-j)`.
#[inline]
fn mul_arr<const N: usize>(a: &[f64; N], b: &[f64; N]) -> [f64; N] {
    let mut h = [0.0; N];
    for (k, hk) in h.iter_mut().enumerate() {
        *hk = dot_rev(&a[..=k], &b[..=k]);
    }
    h
}

/// Truncated square, the Cauchy product with its symmetry used:
/// `h_k = 2 sum_(j < k/2) a_j a_(k-j) + [k even] a_(k/2)^2`.
#[inline]
fn sqr_arr<const N: usize>(a: &[f64; N]) -> [f64; N] {
    let mut h = [0.0; N];
    for (k, hk) in h.iter_mut().enumerate() {
        let half = k.div_ceil(2);
        let mut s = 2.0 * dot_rev(&a[..half], &a[k + 1 - half..=k]);
        if k % 2 == 0 {
            s += a[k / 2] * a[k / 2];
        }
        *hk = s;
    }
    h
}

/// Recursive division `q = a / b`: from `b q = a`, `q_k = (a_k - sum_(j=0..k-1) q_j b_(k-j)) / b_0`.
#[inline]
#[allow(clippy::needless_range_loop)]
fn div_arr<const N: usize>(a: &[f64; N], b: &[f64; N]) -> [f64; N] {
    let mut q = [0.0; N];
    q[0] = a[0] / b[0];
    let rb = b[0].recip();
    for k in 1..N {
        q[k] = (a[k] - dot_rev(&q[..k], &b[1..=k])) * rb;
    }
    q
}

/// Reciprocal `q = 1 / b`: division with `a = 1`, `q_0 = 1/b_0`,
/// `q_k = -(sum_(j=0..k-1) q_j b_(k-j)) / b_0`.
#[inline]
#[allow(clippy::needless_range_loop)]
fn recip_arr<const N: usize>(b: &[f64; N]) -> [f64; N] {
    let mut q = [0.0; N];
    q[0] = b[0].recip();
    for k in 1..N {
        q[k] = -dot_rev(&q[..k], &b[1..=k]) * q[0];
    }
    q
}

/// Square root `s = sqrt(a)`: from `s^2 = a`, `s_0 = sqrt(a_0)`,
/// `s_k = (a_k - sum_(j=1..k-1) s_j s_(k-j)) / (2 s_0)`.
#[inline]
#[allow(clippy::needless_range_loop)]
fn sqrt_arr<const N: usize>(a: &[f64; N]) -> [f64; N] {
    let mut s = [0.0; N];
    s[0] = a[0].sqrt();
    let half_rs0 = 0.5 / s[0];
    for k in 1..N {
        s[k] = (a[k] - dot_rev(&s[1..k], &s[1..k])) * half_rs0;
    }
    s
}

/// The weighted coefficients `j a_j` (the coefficient of `t^(j-1)` in `a'`), times `scale`.
#[inline]
fn weighted<const N: usize>(a: &[f64; N], scale: f64) -> [f64; N] {
    let mut w = *a;
    for (j, wj) in w.iter_mut().enumerate() {
        *wj *= j as f64 * scale;
    }
    w
}

/// The derivative series `a'`: `(a')_m = (m+1) a_(m+1)`, with the (unknown) top coefficient 0.
/// Only its first `N-1` coefficients are meaningful.
#[inline]
fn deriv_arr<const N: usize>(a: &[f64; N]) -> [f64; N] {
    let mut d = [0.0; N];
    for (m, dm) in d.iter_mut().enumerate().take(N - 1) {
        *dm = (m + 1) as f64 * a[m + 1];
    }
    d
}

/// The series `f` with `f_0 = f0` and `f' = g`: `f_k = g_(k-1) / k`.
#[inline]
fn integrate_arr<const N: usize>(f0: f64, g: &[f64; N]) -> [f64; N] {
    let mut f = [0.0; N];
    f[0] = f0;
    for (k, fk) in f.iter_mut().enumerate().skip(1) {
        *fk = g[k - 1] * inv(k);
    }
    f
}

/// Exponential `e = exp(scale a)` given `e_0`: from `e' = scale a' e`,
/// `k e_k = scale sum_(j=1..k) j a_j e_(k-j)`.
#[inline]
#[allow(clippy::needless_range_loop)]
fn exp_arr<const N: usize>(a: &[f64; N], e0: f64, scale: f64) -> [f64; N] {
    let w = weighted(a, scale);
    let mut e = [0.0; N];
    e[0] = e0;
    for k in 1..N {
        e[k] = dot_rev(&w[1..=k], &e[..k]) * inv(k);
    }
    e
}

/// Logarithm `l = ln(a)` given `l_0`: from `a l' = a'`,
/// `l_k = (a_k - (1/k) sum_(j=1..k-1) j l_j a_(k-j)) / a_0`.
#[inline]
#[allow(clippy::needless_range_loop)]
fn ln_arr<const N: usize>(a: &[f64; N], l0: f64) -> [f64; N] {
    let mut l = [0.0; N];
    let mut wl = [0.0; N]; // j l_j
    l[0] = l0;
    let ra = a[0].recip();
    for k in 1..N {
        l[k] = (a[k] - dot_rev(&wl[1..k], &a[1..k]) * inv(k)) * ra;
        wl[k] = k as f64 * l[k];
    }
    l
}

/// Real power `p = a^alpha` given `p_0` (`a_0 != 0`): from `a p' = alpha a' p`,
/// `k a_0 p_k = sum_(j=1..k) ((alpha + 1) j - k) a_j p_(k-j)`.
#[inline]
#[allow(clippy::needless_range_loop)]
fn pow_arr<const N: usize>(a: &[f64; N], alpha: f64, p0: f64) -> [f64; N] {
    let mut p = [0.0; N];
    p[0] = p0;
    let alpha1 = alpha + 1.0;
    let ra = a[0].recip();
    for k in 1..N {
        let kf = k as f64;
        let mut s = 0.0;
        for j in 1..=k {
            s += (alpha1 * j as f64 - kf) * a[j] * p[k - j];
        }
        p[k] = s * inv(k) * ra;
    }
    p
}

/// Integer power by repeated squaring (products only, so exact in the ring of truncated series
/// and valid for `a_0 = 0`).
#[inline]
fn powu_arr<const N: usize>(a: &[f64; N], mut n: u32) -> [f64; N] {
    let mut acc: Option<[f64; N]> = None;
    let mut base = *a;
    loop {
        if n & 1 == 1 {
            acc = Some(match acc {
                None => base,
                Some(r) => mul_arr(&r, &base),
            });
        }
        n >>= 1;
        if n == 0 {
            break;
        }
        base = sqr_arr(&base);
    }
    acc.unwrap_or_else(|| Taylor::<N>::one().c)
}

/// Sine and cosine together: from `s' = a' c`, `c' = -a' s`,
/// `k s_k = sum_(j=1..k) j a_j c_(k-j)`, `k c_k = -sum_(j=1..k) j a_j s_(k-j)`.
#[inline]
#[allow(clippy::needless_range_loop)]
fn sin_cos_arr<const N: usize>(a: &[f64; N]) -> ([f64; N], [f64; N]) {
    let w = weighted(a, 1.0);
    let mut s = [0.0; N];
    let mut c = [0.0; N];
    (s[0], c[0]) = a[0].sin_cos();
    for k in 1..N {
        s[k] = dot_rev(&w[1..=k], &c[..k]) * inv(k);
        c[k] = -dot_rev(&w[1..=k], &s[..k]) * inv(k);
    }
    (s, c)
}

/// Hyperbolic sine and cosine together: from `s' = a' c`, `c' = a' s`,
/// `k s_k = sum_(j=1..k) j a_j c_(k-j)`, `k c_k = sum_(j=1..k) j a_j s_(k-j)`.
#[inline]
#[allow(clippy::needless_range_loop)]
fn sinh_cosh_arr<const N: usize>(a: &[f64; N]) -> ([f64; N], [f64; N]) {
    let w = weighted(a, 1.0);
    let mut s = [0.0; N];
    let mut c = [0.0; N];
    s[0] = a[0].sinh();
    c[0] = a[0].cosh();
    for k in 1..N {
        s[k] = dot_rev(&w[1..=k], &c[..k]) * inv(k);
        c[k] = dot_rev(&w[1..=k], &s[..k]) * inv(k);
    }
    (s, c)
}

/// `max(|x_0|, |y_0|)` when finite and nonzero, else 1: a scale that keeps `x^2 + y^2` (and
/// `1 + a^2`) from overflowing; the functions below are homogeneous of degree 0 in it.
#[inline]
fn scale_of(x0: f64, y0: f64) -> f64 {
    let s = x0.abs().max(y0.abs());
    if s.is_finite() && s > 0.0 { s } else { 1.0 }
}

impl<const N: usize> Taylor<N> {
    /// `atan2(y, x)` for series, from `d atan2(y, x) = (x y' - y x') / (x^2 + y^2)` with `x`, `y`
    /// scaled by `s = max(|x_0|, |y_0|)` against overflow.
    #[inline]
    fn atan2_series(y: &Self, x: &Self) -> Self {
        let f0 = y.c[0].atan2(x.c[0]);
        let s = scale_of(x.c[0], y.c[0]);
        let xs = x.c.map(|v| v / s);
        let ys = y.c.map(|v| v / s);
        let num = sub_arr(
            &mul_arr(&xs, &deriv_arr(&ys)),
            &mul_arr(&ys, &deriv_arr(&xs)),
        );
        let den = add_arr(&sqr_arr(&xs), &sqr_arr(&ys));
        Self::checked(integrate_arr(f0, &div_arr(&num, &den)))
    }

    /// The derivative of `asin` as a series, `a' / sqrt(1 - a^2)`, with `1 - a_0^2` formed as
    /// `(1 - a_0)(1 + a_0)` so that it keeps its digits near `|a_0| = 1`.
    #[inline]
    fn asin_deriv(&self) -> [f64; N] {
        let a0 = self.c[0];
        let mut q = sqr_arr(&self.c).map(|v| -v);
        q[0] = (1.0 - a0) * (1.0 + a0);
        div_arr(&deriv_arr(&self.c), &sqrt_arr(&q))
    }

    /// `j_n(a) = a^n sum_k (-1)^k a^(2k) / (2^k k! (2n+2k+1)!!)` summed to `K = N/2 + 14` terms
    /// (powers of `a^2` by series products): for `|a_0| < 2` every coefficient has converged to
    /// rounding (the tail's share of coefficient `i`, relative to `1/i!`, is below
    /// `2^(2K-i) / (2K-i)!`).
    #[inline]
    fn sph_series(&self, n: u32) -> Self {
        let x2 = Self::new(sqr_arr(&self.c));
        let terms = N / 2 + 14;
        // c_0 = 1/(2n+1)!!
        let mut coef = 1.0;
        for m in 1..=n {
            coef /= (2 * m + 1) as f64;
        }
        let mut power = Self::one();
        let mut sum = Self::constant(coef);
        for k in 1..terms {
            let kf = k as f64;
            coef /= -2.0 * kf * (2.0 * (n as f64) + 2.0 * kf + 1.0);
            power *= x2;
            sum += power * coef;
        }
        sum * self.powi(n as i32)
    }

    /// `j_0(a) = sin a / a`.
    #[inline]
    fn sph_j0_closed(&self) -> Self {
        self.sin() / self
    }

    /// `j_1(a) = (sin a - a cos a) / a^2`.
    #[inline]
    fn sph_j1_closed(&self) -> Self {
        let (s, c) = self.sin_cos();
        (s - self * c) / (self * self)
    }

    /// `j_2(a) = ((3 - a^2) sin a - 3 a cos a) / a^3`.
    #[inline]
    fn sph_j2_closed(&self) -> Self {
        let (s, c) = self.sin_cos();
        let a2 = self * self;
        ((-a2 + 3.0) * s - self * c * 3.0) / (a2 * self)
    }
}

/// Below this `|a_0|` the spherical Bessel functions are summed from their power series, where the
/// closed forms lose digits to cancellation and divide by a small `a_0`.
const SPH_SERIES_BELOW: f64 = 2.0;

/// `a % b` with the `f64` remainder as constant term: `a % b = a - q b` with the integer
/// `q = trunc(a_0 / b_0)` locally constant, so `f_k = a_k - q b_k` for `k >= 1`.
#[inline]
#[allow(clippy::needless_range_loop)]
fn rem_arr<const N: usize>(a: &[f64; N], b: &[f64; N]) -> [f64; N] {
    let r0 = a[0] % b[0];
    let q = ((a[0] - r0) / b[0]).round();
    let mut h = [0.0; N];
    h[0] = r0;
    for k in 1..N {
        h[k] = a[k] - q * b[k];
    }
    h
}

// ---------------------------------------------------------------------------------------------
// Arithmetic operators.
// ---------------------------------------------------------------------------------------------

macro_rules! forward_binop {
    ($trt:ident, $mth:ident, $kernel:expr) => {
        impl<const N: usize> $trt<&Taylor<N>> for &Taylor<N> {
            type Output = Taylor<N>;
            #[inline]
            fn $mth(self, rhs: &Taylor<N>) -> Taylor<N> {
                Taylor::new($kernel(&self.c, &rhs.c))
            }
        }
        impl<const N: usize> $trt<Taylor<N>> for &Taylor<N> {
            type Output = Taylor<N>;
            #[inline]
            fn $mth(self, rhs: Taylor<N>) -> Taylor<N> {
                Taylor::new($kernel(&self.c, &rhs.c))
            }
        }
        impl<const N: usize> $trt<&Taylor<N>> for Taylor<N> {
            type Output = Taylor<N>;
            #[inline]
            fn $mth(self, rhs: &Taylor<N>) -> Taylor<N> {
                Taylor::new($kernel(&self.c, &rhs.c))
            }
        }
        impl<const N: usize> $trt for Taylor<N> {
            type Output = Taylor<N>;
            #[inline]
            fn $mth(self, rhs: Taylor<N>) -> Taylor<N> {
                Taylor::new($kernel(&self.c, &rhs.c))
            }
        }
    };
}

forward_binop!(Add, add, add_arr);
forward_binop!(Sub, sub, sub_arr);
forward_binop!(Mul, mul, mul_arr);
forward_binop!(Div, div, div_arr);
forward_binop!(Rem, rem, rem_arr);

macro_rules! assign_op {
    ($trt:ident, $mth:ident, $kernel:expr) => {
        impl<const N: usize> $trt for Taylor<N> {
            #[inline]
            fn $mth(&mut self, rhs: Taylor<N>) {
                self.c = $kernel(&self.c, &rhs.c);
            }
        }
        impl<const N: usize> $trt<&Taylor<N>> for Taylor<N> {
            #[inline]
            fn $mth(&mut self, rhs: &Taylor<N>) {
                self.c = $kernel(&self.c, &rhs.c);
            }
        }
    };
}

assign_op!(AddAssign, add_assign, add_arr);
assign_op!(SubAssign, sub_assign, sub_arr);
assign_op!(MulAssign, mul_assign, mul_arr);
assign_op!(DivAssign, div_assign, div_arr);
assign_op!(RemAssign, rem_assign, rem_arr);

impl<const N: usize> Neg for Taylor<N> {
    type Output = Taylor<N>;
    #[inline]
    fn neg(self) -> Taylor<N> {
        self.map(|v| -v)
    }
}

impl<const N: usize> Neg for &Taylor<N> {
    type Output = Taylor<N>;
    #[inline]
    fn neg(self) -> Taylor<N> {
        self.map(|v| -v)
    }
}

// Operations with an f64 (a constant series): `+`, `-` and `%` act on the constant term (the
// remainder by a constant has derivative 1), `*` and `/` on every coefficient.
impl<const N: usize> AddAssign<f64> for Taylor<N> {
    #[inline]
    fn add_assign(&mut self, rhs: f64) {
        self.c[0] += rhs;
    }
}

impl<const N: usize> SubAssign<f64> for Taylor<N> {
    #[inline]
    fn sub_assign(&mut self, rhs: f64) {
        self.c[0] -= rhs;
    }
}

impl<const N: usize> MulAssign<f64> for Taylor<N> {
    #[inline]
    fn mul_assign(&mut self, rhs: f64) {
        for v in &mut self.c {
            *v *= rhs;
        }
    }
}

impl<const N: usize> DivAssign<f64> for Taylor<N> {
    #[inline]
    fn div_assign(&mut self, rhs: f64) {
        for v in &mut self.c {
            *v /= rhs;
        }
    }
}

impl<const N: usize> RemAssign<f64> for Taylor<N> {
    #[inline]
    fn rem_assign(&mut self, rhs: f64) {
        self.c[0] %= rhs;
    }
}

macro_rules! scalar_binop {
    ($trt:ident, $mth:ident, $assign:ident) => {
        impl<const N: usize> $trt<f64> for Taylor<N> {
            type Output = Taylor<N>;
            #[inline]
            fn $mth(mut self, rhs: f64) -> Taylor<N> {
                self.$assign(rhs);
                self
            }
        }
        impl<const N: usize> $trt<f64> for &Taylor<N> {
            type Output = Taylor<N>;
            #[inline]
            fn $mth(self, rhs: f64) -> Taylor<N> {
                let mut r = *self;
                r.$assign(rhs);
                r
            }
        }
    };
}

scalar_binop!(Add, add, add_assign);
scalar_binop!(Sub, sub, sub_assign);
scalar_binop!(Mul, mul, mul_assign);
scalar_binop!(Div, div, div_assign);
scalar_binop!(Rem, rem, rem_assign);

// f64 on the left (not needed by `DualNum`, convenient in non-generic code).
impl<const N: usize> Add<Taylor<N>> for f64 {
    type Output = Taylor<N>;
    #[inline]
    fn add(self, rhs: Taylor<N>) -> Taylor<N> {
        rhs + self
    }
}

impl<const N: usize> Sub<Taylor<N>> for f64 {
    type Output = Taylor<N>;
    #[inline]
    fn sub(self, rhs: Taylor<N>) -> Taylor<N> {
        Taylor::new(sub_arr(&Taylor::<N>::constant(self).c, &rhs.c))
    }
}

impl<const N: usize> Mul<Taylor<N>> for f64 {
    type Output = Taylor<N>;
    #[inline]
    fn mul(self, rhs: Taylor<N>) -> Taylor<N> {
        rhs * self
    }
}

impl<const N: usize> Div<Taylor<N>> for f64 {
    type Output = Taylor<N>;
    #[inline]
    fn div(self, rhs: Taylor<N>) -> Taylor<N> {
        Taylor::new(recip_arr(&rhs.c)).map(|v| v * self)
    }
}

// ---------------------------------------------------------------------------------------------
// num-traits and std traits.
// ---------------------------------------------------------------------------------------------

impl<const N: usize> Default for Taylor<N> {
    #[inline]
    fn default() -> Self {
        Self::zero()
    }
}

impl<const N: usize> From<f64> for Taylor<N> {
    #[inline]
    fn from(x: f64) -> Self {
        Self::constant(x)
    }
}

impl<const N: usize> Zero for Taylor<N> {
    #[inline]
    fn zero() -> Self {
        Self::constant(0.0)
    }

    /// Whether the constant term is zero (num-dual's convention).
    #[inline]
    fn is_zero(&self) -> bool {
        self.c[0].is_zero()
    }
}

impl<const N: usize> One for Taylor<N> {
    #[inline]
    fn one() -> Self {
        Self::constant(1.0)
    }

    /// Whether the constant term is one (num-dual's convention).
    #[inline]
    fn is_one(&self) -> bool {
        self.c[0].is_one()
    }
}

impl<const N: usize> Num for Taylor<N> {
    type FromStrRadixErr = <f64 as Num>::FromStrRadixErr;

    /// Parses an `f64` and returns it as a constant series.
    #[inline]
    fn from_str_radix(s: &str, radix: u32) -> Result<Self, Self::FromStrRadixErr> {
        <f64 as Num>::from_str_radix(s, radix).map(Self::constant)
    }
}

impl<const N: usize> Signed for Taylor<N> {
    /// `a` or `-a` by the sign bit of the constant term (num-dual's convention).
    #[inline]
    fn abs(&self) -> Self {
        if self.is_positive() { *self } else { -self }
    }

    #[inline]
    fn abs_sub(&self, other: &Self) -> Self {
        if self.c[0] > other.c[0] {
            self - other
        } else {
            Self::zero()
        }
    }

    /// The constant `1`, `0` or `-1` by the constant term (num-dual's convention; `+0.0` counts as
    /// positive, as in `num_traits::Signed for f64`).
    #[inline]
    fn signum(&self) -> Self {
        if self.is_positive() {
            Self::one()
        } else if self.is_zero() {
            Self::zero()
        } else {
            -Self::one()
        }
    }

    #[inline]
    fn is_positive(&self) -> bool {
        Signed::is_positive(&self.c[0])
    }

    #[inline]
    fn is_negative(&self) -> bool {
        Signed::is_negative(&self.c[0])
    }
}

impl<const N: usize> Inv for Taylor<N> {
    type Output = Self;
    #[inline]
    fn inv(self) -> Self {
        self.recip()
    }
}

impl<const N: usize> Sum for Taylor<N> {
    #[inline]
    fn sum<I: Iterator<Item = Self>>(iter: I) -> Self {
        iter.fold(Self::zero(), |acc, x| acc + x)
    }
}

impl<'a, const N: usize> Sum<&'a Taylor<N>> for Taylor<N> {
    #[inline]
    fn sum<I: Iterator<Item = &'a Taylor<N>>>(iter: I) -> Self {
        iter.fold(Self::zero(), |acc, x| acc + x)
    }
}

impl<const N: usize> Product for Taylor<N> {
    #[inline]
    fn product<I: Iterator<Item = Self>>(iter: I) -> Self {
        iter.fold(Self::one(), |acc, x| acc * x)
    }
}

impl<'a, const N: usize> Product<&'a Taylor<N>> for Taylor<N> {
    #[inline]
    fn product<I: Iterator<Item = &'a Taylor<N>>>(iter: I) -> Self {
        iter.fold(Self::one(), |acc, x| acc * x)
    }
}

macro_rules! from_primitive {
    ($($mth:ident: $t:ty),*) => {
        impl<const N: usize> FromPrimitive for Taylor<N> {
            $(
                #[inline]
                fn $mth(n: $t) -> Option<Self> {
                    <f64 as FromPrimitive>::$mth(n).map(Self::constant)
                }
            )*
        }
    };
}

from_primitive!(
    from_isize: isize, from_i8: i8, from_i16: i16, from_i32: i32, from_i64: i64,
    from_i128: i128, from_usize: usize, from_u8: u8, from_u16: u16, from_u32: u32,
    from_u64: u64, from_u128: u128, from_f32: f32, from_f64: f64
);

/// Compares the constant terms only (num-dual's convention), so generic code branches as the
/// `f64` code does.
impl<const N: usize> PartialEq for Taylor<N> {
    #[inline]
    fn eq(&self, other: &Self) -> bool {
        self.c[0] == other.c[0]
    }
}

/// Compares the constant term with the `f64`.
impl<const N: usize> PartialEq<f64> for Taylor<N> {
    #[inline]
    fn eq(&self, other: &f64) -> bool {
        self.c[0] == *other
    }
}

/// Orders by the constant terms only (num-dual's convention).
impl<const N: usize> PartialOrd for Taylor<N> {
    #[inline]
    fn partial_cmp(&self, other: &Self) -> Option<std::cmp::Ordering> {
        self.c[0].partial_cmp(&other.c[0])
    }
}

/// Orders the constant term against the `f64`.
impl<const N: usize> PartialOrd<f64> for Taylor<N> {
    #[inline]
    fn partial_cmp(&self, other: &f64) -> Option<std::cmp::Ordering> {
        self.c[0].partial_cmp(other)
    }
}

/// `c0 + c1t + c2t^2 + ...`; a precision (`{:.3}`) applies to every coefficient.
impl<const N: usize> fmt::Display for Taylor<N> {
    fn fmt(&self, f: &mut fmt::Formatter) -> fmt::Result {
        fmt::Display::fmt(&self.c[0], f)?;
        for (k, c) in self.c.iter().enumerate().skip(1) {
            f.write_str(" + ")?;
            fmt::Display::fmt(c, f)?;
            if k == 1 {
                f.write_str("t")?;
            } else {
                write!(f, "t^{k}")?;
            }
        }
        Ok(())
    }
}

impl<const N: usize> DualStruct for Taylor<N> {
    type Real = f64;
    type Inner = f64;

    #[inline]
    fn re(&self) -> f64 {
        self.c[0]
    }

    #[inline]
    fn from_inner(inner: &f64) -> Self {
        Self::constant(*inner)
    }
}

impl<const N: usize> Mappable<Self> for Taylor<N> {
    type Output<O> = O;

    #[inline]
    fn map_dual<M: Fn(Self) -> O, O>(self, f: M) -> O {
        f(self)
    }
}

// ---------------------------------------------------------------------------------------------
// DualNum: the elementary functions.
// ---------------------------------------------------------------------------------------------

impl<const N: usize> DualNum for Taylor<N> {
    type Primitive = f64;

    /// Coefficients up to `t^(N-1)`: derivatives up to order `N-1`.
    const NDERIV: usize = N - 1;

    type InnerDual = f64;

    /// The constant series.
    #[inline]
    fn from_re(re: f64) -> Self {
        Self::constant(re)
    }

    /// Every coefficient times `factor`.
    #[inline]
    fn scale(self, factor: &f64) -> Self {
        self * *factor
    }

    /// `1/a` by recursive division: `q_0 = 1/a_0`, `q_k = -(sum_(j<k) q_j a_(k-j)) / a_0`.
    #[inline]
    fn recip(&self) -> Self {
        Self::new(recip_arr(&self.c))
    }

    /// `a^n` by repeated squaring of the series (then a reciprocal for `n < 0`): valid for
    /// `a_0 = 0`; the constant term is `a_0.powi(n)`.
    #[inline]
    fn powi(&self, n: i32) -> Self {
        match n {
            0 => Self::one(),
            1 => *self,
            2 => Self::new(sqr_arr(&self.c)),
            -1 => self.recip(),
            _ => {
                let p = powu_arr(&self.c, n.unsigned_abs());
                let p = if n < 0 { recip_arr(&p) } else { p };
                Self::new(p).with_c0(self.c[0].powi(n))
            }
        }
    }

    /// `a^n = exp(n ln a)`. For an integer `n` (in `i32` range) it is [`powi`](DualNum::powi):
    /// products only, exact in the ring of truncated series and valid for `a_0 <= 0`. Otherwise
    /// the power recurrence that follows from `a p' = n a' p`:
    /// `k a_0 p_k = sum_(j=1..k) ((n+1) j - k) a_j p_(k-j)`, `p_0 = a_0.powf(n)` (NaN for
    /// `a_0 < 0`; for `a_0 = 0` the higher coefficients are NaN: `t^n` is not a power series).
    /// The constant term is `a_0.powf(n)` in every case.
    #[inline]
    fn powf(&self, n: f64) -> Self {
        let a0 = self.c[0];
        if n.fract() == 0.0 && n.abs() <= i32::MAX as f64 {
            self.powi(n as i32).with_c0(a0.powf(n))
        } else if a0 == 0.0 {
            let mut c = [f64::NAN; N];
            c[0] = a0.powf(n);
            Self::new(c)
        } else {
            Self::checked(pow_arr(&self.c, n, a0.powf(n)))
        }
    }

    /// `sqrt(a)` from `s^2 = a`: `s_0 = sqrt(a_0)`, `s_k = (a_k - sum_(j=1..k-1) s_j s_(k-j)) / (2 s_0)`.
    #[inline]
    fn sqrt(&self) -> Self {
        Self::checked(sqrt_arr(&self.c))
    }

    /// `cbrt(a)` by the power recurrence with `n = 1/3` and `p_0 = cbrt(a_0)` (valid for `a_0 < 0`).
    #[inline]
    fn cbrt(&self) -> Self {
        Self::checked(pow_arr(&self.c, 1.0 / 3.0, self.c[0].cbrt()))
    }

    /// `exp(a)` from `e' = a' e`: `k e_k = sum_(j=1..k) j a_j e_(k-j)`, `e_0 = exp(a_0)`.
    #[inline]
    fn exp(&self) -> Self {
        Self::checked(exp_arr(&self.c, self.c[0].exp(), 1.0))
    }

    /// `2^a = exp(a ln 2)`: the `exp` recurrence with `a` scaled by `ln 2`, `e_0 = exp2(a_0)`.
    #[inline]
    fn exp2(&self) -> Self {
        Self::checked(exp_arr(&self.c, self.c[0].exp2(), std::f64::consts::LN_2))
    }

    /// `exp(a) - 1`: the `exp` recurrence for `exp(a)`, then the constant term replaced by
    /// `exp_m1(a_0)`, which keeps the digits of a small `a_0`.
    #[inline]
    fn exp_m1(&self) -> Self {
        let a0 = self.c[0];
        Self::checked(exp_arr(&self.c, a0.exp(), 1.0)).with_c0(a0.exp_m1())
    }

    /// `ln(a)` from `a l' = a'`: `l_k = (a_k - (1/k) sum_(j=1..k-1) j l_j a_(k-j)) / a_0`,
    /// `l_0 = ln(a_0)`.
    #[inline]
    fn ln(&self) -> Self {
        Self::checked(ln_arr(&self.c, self.c[0].ln()))
    }

    /// `ln(a) / ln(base)`: the `ln` recurrence, divided by `ln(base)`; `l_0 = a_0.log(base)`.
    #[inline]
    fn log(&self, base: f64) -> Self {
        let lb = base.ln();
        let mut l = ln_arr(&self.c, 0.0).map(|v| v / lb);
        l[0] = self.c[0].log(base);
        Self::checked(l)
    }

    /// `log2(a)`: the `ln` recurrence divided by `ln 2`; `l_0 = log2(a_0)`.
    #[inline]
    fn log2(&self) -> Self {
        let mut l = ln_arr(&self.c, 0.0).map(|v| v / std::f64::consts::LN_2);
        l[0] = self.c[0].log2();
        Self::checked(l)
    }

    /// `log10(a)`: the `ln` recurrence divided by `ln 10`; `l_0 = log10(a_0)`.
    #[inline]
    fn log10(&self) -> Self {
        let mut l = ln_arr(&self.c, 0.0).map(|v| v / std::f64::consts::LN_10);
        l[0] = self.c[0].log10();
        Self::checked(l)
    }

    /// `ln(1 + a)`: the `ln` recurrence for `b = 1 + a` (`b_0 = 1 + a_0`), with the constant term
    /// `ln_1p(a_0)`, which keeps the digits of a small `a_0`.
    #[inline]
    fn ln_1p(&self) -> Self {
        let mut b = self.c;
        b[0] += 1.0;
        Self::checked(ln_arr(&b, self.c[0].ln_1p()))
    }

    /// `sin(a)`, from the coupled recurrences of [`sin_cos`](DualNum::sin_cos).
    #[inline]
    fn sin(&self) -> Self {
        self.sin_cos().0
    }

    /// `cos(a)`, from the coupled recurrences of [`sin_cos`](DualNum::sin_cos).
    #[inline]
    fn cos(&self) -> Self {
        self.sin_cos().1
    }

    /// `tan(a) = sin(a) / cos(a)` (series division), with the constant term `tan(a_0)`.
    #[inline]
    fn tan(&self) -> Self {
        let (s, c) = sin_cos_arr(&self.c);
        Self::checked(div_arr(&s, &c)).with_c0(self.c[0].tan())
    }

    /// `(sin a, cos a)` from `s' = a' c`, `c' = -a' s`:
    /// `k s_k = sum_(j=1..k) j a_j c_(k-j)`, `k c_k = -sum_(j=1..k) j a_j s_(k-j)`.
    #[inline]
    fn sin_cos(&self) -> (Self, Self) {
        let (s, c) = sin_cos_arr(&self.c);
        (Self::checked(s), Self::checked(c))
    }

    /// `asin(a)` integrated from `asin' = a' / sqrt(1 - a^2)` (series square root and division),
    /// `f_0 = asin(a_0)`.
    #[inline]
    fn asin(&self) -> Self {
        Self::checked(integrate_arr(self.c[0].asin(), &self.asin_deriv()))
    }

    /// `acos(a)` integrated from `acos' = -a' / sqrt(1 - a^2)`, `f_0 = acos(a_0)`.
    #[inline]
    fn acos(&self) -> Self {
        let g = self.asin_deriv().map(|v| -v);
        Self::checked(integrate_arr(self.c[0].acos(), &g))
    }

    /// `atan(a) = atan2(a, 1)`: integrated from `atan' = a' / (1 + a^2)`, scaled by
    /// `max(1, |a_0|)` against overflow; `f_0 = atan(a_0)`.
    #[inline]
    fn atan(&self) -> Self {
        Self::atan2_series(self, &Self::one()).with_c0(self.c[0].atan())
    }

    /// `atan2(a, x)`: `f_0 = atan2(a_0, x_0)`, higher terms integrated from
    /// `d atan2(y, x) = (x y' - y x') / (x^2 + y^2)`, with `x`, `y` scaled by `max(|x_0|, |y_0|)`.
    #[inline]
    fn atan2(&self, other: Self) -> Self {
        Self::atan2_series(self, &other)
    }

    /// `sinh(a)`, from the coupled recurrences `s' = a' c`, `c' = a' s` of sinh and cosh.
    #[inline]
    fn sinh(&self) -> Self {
        Self::checked(sinh_cosh_arr(&self.c).0)
    }

    /// `cosh(a)`, from the coupled recurrences `s' = a' c`, `c' = a' s` of sinh and cosh.
    #[inline]
    fn cosh(&self) -> Self {
        Self::checked(sinh_cosh_arr(&self.c).1)
    }

    /// `tanh(a)` from `t' = a' u` with `u = 1 - t^2`: `k t_k = sum_(j=1..k) j a_j u_(k-j)`, then
    /// `u_k = -sum_(j=0..k) t_j t_(k-j)`; `t_0 = tanh(a_0)`, `u_0 = 1/cosh(a_0)^2`. Unlike
    /// `sinh/cosh` it does not overflow for large `|a_0|`.
    #[inline]
    #[allow(clippy::needless_range_loop)]
    fn tanh(&self) -> Self {
        let a = &self.c;
        let w = weighted(a, 1.0);
        let mut t = [0.0; N];
        let mut u = [0.0; N];
        t[0] = a[0].tanh();
        let ch = a[0].cosh();
        u[0] = 1.0 / (ch * ch);
        for k in 1..N {
            t[k] = dot_rev(&w[1..=k], &u[..k]) * inv(k);
            u[k] = -dot_rev(&t[..=k], &t[..=k]);
        }
        Self::checked(t)
    }

    /// `asinh(a)` integrated from `asinh' = a' / sqrt(1 + a^2)`, with `a` scaled by
    /// `s = max(1, |a_0|)` (`= (a'/s) / sqrt(1/s^2 + (a/s)^2)`) against overflow.
    #[inline]
    fn asinh(&self) -> Self {
        let s = scale_of(self.c[0], 1.0);
        let a = self.c.map(|v| v / s);
        let mut q = sqr_arr(&a);
        q[0] += 1.0 / (s * s);
        let g = div_arr(&deriv_arr(&a), &sqrt_arr(&q));
        Self::checked(integrate_arr(self.c[0].asinh(), &g))
    }

    /// `acosh(a)` integrated from `acosh' = a' / sqrt(a^2 - 1)`, with `a` scaled by `a_0` and
    /// `a_0^2 - 1` formed as `(a_0 - 1)(a_0 + 1)`; NaN for `a_0 < 1`.
    #[inline]
    fn acosh(&self) -> Self {
        let a0 = self.c[0];
        if a0.is_nan() || a0 < 1.0 {
            return Self::new([f64::NAN; N]);
        }
        let s = a0;
        let a = self.c.map(|v| v / s);
        let mut q = sqr_arr(&a);
        q[0] = ((a0 - 1.0) / s) * ((a0 + 1.0) / s);
        let g = div_arr(&deriv_arr(&a), &sqrt_arr(&q));
        Self::checked(integrate_arr(a0.acosh(), &g))
    }

    /// `atanh(a)` integrated from `atanh' = a' / (1 - a^2)`, with `1 - a_0^2` formed as
    /// `(1 - a_0)(1 + a_0)`; NaN for `|a_0| > 1`.
    #[inline]
    fn atanh(&self) -> Self {
        let a0 = self.c[0];
        let mut q = sqr_arr(&self.c).map(|v| -v);
        q[0] = (1.0 - a0) * (1.0 + a0);
        let g = div_arr(&deriv_arr(&self.c), &q);
        Self::checked(integrate_arr(a0.atanh(), &g))
    }

    /// `j_0(a) = sin(a)/a`; for `|a_0| < 2` summed from `sum_k (-1)^k a^(2k) / (2k+1)!`.
    #[inline]
    fn sph_j0(&self) -> Self {
        if self.c[0].abs() < SPH_SERIES_BELOW {
            self.sph_series(0)
        } else {
            self.sph_j0_closed()
        }
    }

    /// `j_1(a) = (sin a - a cos a)/a^2`; for `|a_0| < 2` summed from
    /// `a sum_k (-1)^k a^(2k) / (2^k k! (2k+3)!!)`.
    #[inline]
    fn sph_j1(&self) -> Self {
        if self.c[0].abs() < SPH_SERIES_BELOW {
            self.sph_series(1)
        } else {
            self.sph_j1_closed()
        }
    }

    /// `j_2(a) = ((3 - a^2) sin a - 3 a cos a)/a^3`; for `|a_0| < 2` summed from
    /// `a^2 sum_k (-1)^k a^(2k) / (2^k k! (2k+5)!!)`.
    #[inline]
    fn sph_j2(&self) -> Self {
        if self.c[0].abs() < SPH_SERIES_BELOW {
            self.sph_series(2)
        } else {
            self.sph_j2_closed()
        }
    }

    /// `self * a + b` with the constant term fused (`a_0.mul_add(..)`, as `f64` does).
    #[inline]
    fn mul_add(&self, a: Self, b: Self) -> Self {
        let c0 = self.c[0].mul_add(a.c[0], b.c[0]);
        Self::new(add_arr(&mul_arr(&self.c, &a.c), &b.c)).with_c0(c0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use num_dual::{Dual, Dual3_64, implicit_derivative, third_derivative};
    use std::f64::consts::{LN_2, LN_10, PI};

    /// `|got - want| <= rel * max(|want|, floor)` for every coefficient.
    #[track_caller]
    fn assert_series(got: &[f64], want: &[f64], rel: f64, floor: f64, what: &str) {
        assert_eq!(got.len(), want.len());
        for (k, (g, w)) in got.iter().zip(want).enumerate() {
            let tol = rel * w.abs().max(floor);
            assert!(
                (g - w).abs() <= tol,
                "{what}: coefficient {k}: got {g:e}, want {w:e} (error {:e}, tolerance {tol:e})\n got  {got:?}\n want {want:?}",
                (g - w).abs()
            );
        }
    }

    const REL: f64 = 1e-13;

    fn factorial(n: usize) -> f64 {
        (1..=n).map(|k| k as f64).product()
    }

    /// `x0 + d + d^2/4 - d^3/10` with `d = x - x0`: a nonlinear inner function that keeps the point.
    fn warp<D: DualNum<Primitive = f64> + Copy>(x: D, x0: f64, on: bool) -> D {
        if on {
            let d = x - x0;
            x + d * d * 0.25 - d * d * d * 0.1
        } else {
            x
        }
    }

    /// Compares `body` on `Taylor<4>` against num-dual's `Dual3_64` (`c_k = f^(k) / k!`), for the
    /// identity and for a nonlinear inner function.
    macro_rules! vs_dual3 {
        ($name:expr, |$x:ident| $body:expr, $points:expr) => {
            for &x0 in $points.iter() {
                for on in [false, true] {
                    let d = {
                        let $x = warp(Dual3_64::from_re(x0).derivative(), x0, on);
                        $body
                    };
                    let t = {
                        let $x = warp(Taylor::<4>::variable(x0), x0, on);
                        $body
                    };
                    let want = [d.re, d.v1, d.v2 / 2.0, d.v3 / 6.0];
                    let what = format!("{} at {x0} (warped: {on})", $name);
                    assert_series(&t.coeffs(), &want, REL, 1e-2, &what);
                }
            }
        };
    }

    const GENERAL: [f64; 3] = [0.3, -1.2, 2.5];
    const POSITIVE: [f64; 3] = [0.3, 1.7, 4.0];
    const UNIT: [f64; 3] = [0.3, -0.6, 0.9];

    #[test]
    #[allow(clippy::op_ref)] // the reference operators are what num-dual's generic code calls
    fn arithmetic_matches_dual3() {
        vs_dual3!(
            "poly",
            |x| (x - 0.5) * (x + 1.5) * x - x * 2.0 + 1.0,
            GENERAL
        );
        vs_dual3!("ratio", |x| (x * x + 2.0) / (x * x + 1.0) / 3.0, GENERAL);
        vs_dual3!("mixed", |x| x * x.sin() - x.exp() / (x + 3.0), GENERAL);
        vs_dual3!(
            "ref ops",
            |x| &x * &x - &x / &(x + 4.0) + &x - x * &x,
            GENERAL
        );
        vs_dual3!("neg", |x| -x * x.exp(), GENERAL);
        vs_dual3!("recip", |x| x.recip(), GENERAL);
        vs_dual3!("inv", |x| x.inv(), GENERAL);
        vs_dual3!("scale", |x| x.exp().scale(&3.5), GENERAL);
        vs_dual3!("abs", |x| (x * x.exp()).abs(), GENERAL);
        vs_dual3!("mul_add", |x| x.mul_add(x.sin(), x.exp()), GENERAL);
        vs_dual3!(
            "assign",
            |x| {
                let mut y = x;
                y += x * 2.0;
                y -= x * x;
                y *= x;
                y /= x + 3.0;
                y += 1.0;
                y -= 0.25;
                y *= 2.0;
                y /= 3.0;
                y
            },
            GENERAL
        );
    }

    #[test]
    fn powers_match_dual3() {
        for n in [0, 1, 2, 3, 4, 5, 7, -1, -2, -3] {
            vs_dual3!(format!("powi({n})"), |x| x.powi(n), GENERAL);
        }
        for n in [2.5, 0.5, -1.3, 3.0, 2.0, 1.0 / 3.0, 7.25] {
            vs_dual3!(format!("powf({n})"), |x| x.powf(n), POSITIVE);
        }
        vs_dual3!("powf(3) of negative", |x| x.powf(3.0), [-1.2, -0.4]);
        vs_dual3!("powd", |x| x.powd(x * 0.5), POSITIVE);
        vs_dual3!("sqrt", |x| x.sqrt(), POSITIVE);
        vs_dual3!("cbrt", |x| x.cbrt(), [0.3, 1.7, 4.0, -2.0]);
    }

    #[test]
    fn exp_log_match_dual3() {
        let points = [0.3, -1.2, 2.5, 1e-9];
        vs_dual3!("exp", |x| x.exp(), points);
        vs_dual3!("exp2", |x| x.exp2(), points);
        vs_dual3!("exp_m1", |x| x.exp_m1(), points);
        vs_dual3!("ln", |x| x.ln(), POSITIVE);
        vs_dual3!("log(3)", |x| x.log(3.0), POSITIVE);
        vs_dual3!("log2", |x| x.log2(), POSITIVE);
        vs_dual3!("log10", |x| x.log10(), POSITIVE);
        vs_dual3!("ln_1p", |x| x.ln_1p(), [0.3, -0.6, 2.5, 1e-9]);
    }

    #[test]
    fn trig_match_dual3() {
        vs_dual3!("sin", |x| x.sin(), GENERAL);
        vs_dual3!("cos", |x| x.cos(), GENERAL);
        vs_dual3!("tan", |x| x.tan(), GENERAL);
        vs_dual3!("sin_cos.0", |x| x.sin_cos().0, GENERAL);
        vs_dual3!("sin_cos.1", |x| x.sin_cos().1, GENERAL);
        vs_dual3!("asin", |x| x.asin(), UNIT);
        vs_dual3!("acos", |x| x.acos(), UNIT);
        vs_dual3!("atan", |x| x.atan(), GENERAL);
        vs_dual3!("atan2 (y, x^2+1/2)", |x| x.atan2(x * x + 0.5), GENERAL);
        vs_dual3!("atan2 (x^2+1/2, y)", |x| (x * x + 0.5).atan2(x), GENERAL);
        vs_dual3!("atan2 (-y, y-3)", |x| (-x).atan2(x - 3.0), GENERAL);
    }

    #[test]
    fn hyperbolic_match_dual3() {
        vs_dual3!("sinh", |x| x.sinh(), GENERAL);
        vs_dual3!("cosh", |x| x.cosh(), GENERAL);
        vs_dual3!("tanh", |x| x.tanh(), GENERAL);
        vs_dual3!("asinh", |x| x.asinh(), GENERAL);
        vs_dual3!("acosh", |x| x.acosh(), [1.2, 2.5, 7.0]);
        vs_dual3!("atanh", |x| x.atanh(), UNIT);
    }

    #[test]
    fn spherical_bessel_match_dual3() {
        // num-dual's closed forms lose digits below |x| ~ 1 (j2 most), so the points start there.
        let points = [1.3, -1.9, 2.5, 6.0];
        vs_dual3!("sph_j0", |x| x.sph_j0(), points);
        vs_dual3!("sph_j1", |x| x.sph_j1(), points);
        vs_dual3!("sph_j2", |x| x.sph_j2(), points);
    }

    type T10 = Taylor<10>;

    fn t10(x0: f64) -> T10 {
        T10::variable(x0)
    }

    /// Coefficients `f(k)` for `k < 10`.
    fn series(f: impl Fn(usize) -> f64) -> [f64; 10] {
        std::array::from_fn(f)
    }

    /// Only odd powers: `f(n)` at `t^(2n+1)`.
    fn odd(f: impl Fn(usize) -> f64) -> [f64; 10] {
        series(|k| if k % 2 == 1 { f(k / 2) } else { 0.0 })
    }

    /// Binomial coefficients `C(alpha, k)`.
    fn binomial(alpha: f64) -> [f64; 10] {
        let mut b = [1.0; 10];
        for k in 1..10 {
            b[k] = b[k - 1] * (alpha - (k - 1) as f64) / k as f64;
        }
        b
    }

    fn sign(n: usize) -> f64 {
        if n.is_multiple_of(2) { 1.0 } else { -1.0 }
    }

    /// Bernoulli numbers `B_2, B_4, ..., B_10`.
    const BERNOULLI: [f64; 5] = [1.0 / 6.0, -1.0 / 30.0, 1.0 / 42.0, -1.0 / 30.0, 5.0 / 66.0];

    /// `2^(2n) (2^(2n) - 1) B_(2n) / (2n)!` for `n = m + 1`: the coefficient of `t^(2n-1)` of
    /// `tanh` (of `tan` with `|B_(2n)|`).
    fn tanh_coef(m: usize) -> f64 {
        let n = m + 1;
        let p = 4f64.powi(n as i32);
        p * (p - 1.0) * BERNOULLI[m] / factorial(2 * n)
    }

    #[test]
    fn closed_form_series_order_10() {
        let t = t10(0.0);
        let check = |got: T10, want: [f64; 10], what: &str| {
            assert_series(&got.coeffs(), &want, REL, 1e-300, what)
        };
        let inv_fact = series(|k| 1.0 / factorial(k));
        check(t.exp(), inv_fact, "exp(t)");
        let e = std::f64::consts::E;
        check(t10(1.0).exp(), inv_fact.map(|v| v * e), "exp(1+t)");
        check(
            t.exp2(),
            series(|k| LN_2.powi(k as i32) / factorial(k)),
            "exp2(t)",
        );
        check(
            t.exp_m1(),
            series(|k| if k == 0 { 0.0 } else { 1.0 / factorial(k) }),
            "exp_m1(t)",
        );
        // exp_m1 at a tiny point keeps the digits of the constant term: expm1(1e-10) = 1e-10 + 5e-21.
        let x0 = 1e-10;
        let em = x0.exp();
        check(
            t10(x0).exp_m1(),
            series(|k| {
                if k == 0 {
                    1e-10 + 5e-21 + 1e-30 / 6.0
                } else {
                    em / factorial(k)
                }
            }),
            "exp_m1(1e-10 + t)",
        );
        check(t.sin(), odd(|n| sign(n) / factorial(2 * n + 1)), "sin(t)");
        check(
            t.cos(),
            series(|k| {
                if k % 2 == 0 {
                    sign(k / 2) / factorial(k)
                } else {
                    0.0
                }
            }),
            "cos(t)",
        );
        let x0 = 0.7f64;
        let (s0, c0) = x0.sin_cos();
        let sin_shift = |k: usize| [s0, c0, -s0, -c0][k % 4] / factorial(k);
        let cos_shift = |k: usize| [c0, -s0, -c0, s0][k % 4] / factorial(k);
        check(t10(x0).sin(), series(sin_shift), "sin(0.7+t)");
        check(t10(x0).cos(), series(cos_shift), "cos(0.7+t)");
        let log1p = series(|k| if k == 0 { 0.0 } else { -sign(k) / k as f64 });
        check(t10(1.0).ln(), log1p, "ln(1+t)");
        check(t.ln_1p(), log1p, "ln_1p(t)");
        check(t10(1.0).log2(), log1p.map(|v| v / LN_2), "log2(1+t)");
        check(t10(1.0).log10(), log1p.map(|v| v / LN_10), "log10(1+t)");
        check(
            t10(1.0).log(3.0),
            log1p.map(|v| v / 3f64.ln()),
            "log_3(1+t)",
        );
        // ln_1p at a tiny point: ln(1 + 1e-10) = 1e-10 - 5e-21, then (-1)^(k+1) / (k (1+x0)^k).
        let x0 = 1e-10;
        check(
            t10(x0).ln_1p(),
            series(|k| {
                if k == 0 {
                    1e-10 - 5e-21 + 1e-30 / 3.0
                } else {
                    -sign(k) / (k as f64 * (1.0 + x0).powi(k as i32))
                }
            }),
            "ln_1p(1e-10 + t)",
        );
        check((1.0 - t).recip(), [1.0; 10], "1/(1-t)");
        check(1.0 / (1.0 - t), [1.0; 10], "f64 / (1-t)");
        check(T10::one() / (T10::one() - t), [1.0; 10], "1 / (1-t)");
        check(t10(1.0).sqrt(), binomial(0.5), "sqrt(1+t)");
        check(t10(1.0).cbrt(), binomial(1.0 / 3.0), "cbrt(1+t)");
        let b = binomial(1.0 / 3.0);
        check(
            t10(-1.0).cbrt(),
            series(|k| sign(k + 1) * b[k]),
            "cbrt(-1+t) = -cbrt(1-t)",
        );
        for alpha in [2.5, -1.5, 0.3, 12.0] {
            check(
                t10(1.0).powf(alpha),
                binomial(alpha),
                &format!("(1+t)^{alpha}"),
            );
        }
        for n in [3, -3, 9, 12] {
            check(
                t10(1.0).powi(n),
                binomial(n as f64),
                &format!("(1+t)^{n} (powi)"),
            );
        }
        check(
            (t * 2.0).powi(5),
            series(|k| if k == 5 { 32.0 } else { 0.0 }),
            "(2t)^5",
        );
        check(t.powi(9), series(|k| if k == 9 { 1.0 } else { 0.0 }), "t^9");
        check(t.powi(12), [0.0; 10], "t^12");
        check(
            t.powf(3.0),
            series(|k| if k == 3 { 1.0 } else { 0.0 }),
            "t^3.0",
        );
        check(
            (t + t * t).powf(2.0),
            [0.0, 0.0, 1.0, 2.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0],
            "(t+t^2)^2",
        );
        check(t.atan(), odd(|n| sign(n) / (2 * n + 1) as f64), "atan(t)");
        check(
            t.atan2(T10::one()),
            odd(|n| sign(n) / (2 * n + 1) as f64),
            "atan2(t, 1)",
        );
        let asin = |n: usize| {
            factorial(2 * n) / (4f64.powi(n as i32) * factorial(n).powi(2) * (2 * n + 1) as f64)
        };
        check(t.asin(), odd(asin), "asin(t)");
        check(
            t.acos(),
            series(|k| if k == 0 { PI / 2.0 } else { -odd(asin)[k] }),
            "acos(t)",
        );
        check(t.asinh(), odd(|n| sign(n) * asin(n)), "asinh(t)");
        check(t.atanh(), odd(|n| 1.0 / (2 * n + 1) as f64), "atanh(t)");
        check(t.tanh(), odd(tanh_coef), "tanh(t)");
        check(t.tan(), odd(|m| tanh_coef(m).abs()), "tan(t)");
        check(t.sinh(), odd(|n| 1.0 / factorial(2 * n + 1)), "sinh(t)");
        check(
            t.cosh(),
            series(|k| if k % 2 == 0 { 1.0 / factorial(k) } else { 0.0 }),
            "cosh(t)",
        );
        // Spherical Bessel functions at 0, from the series of their sin/cos forms:
        // j0 = sum (-1)^m t^(2m)/(2m+1)!, j1: t^(2m-1) has (-1)^(m+1) 2m/(2m+1)!,
        // j2: t^(2m-2) has (-1)^m 4m(m-1)/(2m+1)!.
        check(
            t.sph_j0(),
            series(|k| {
                if k % 2 == 0 {
                    sign(k / 2) / factorial(k + 1)
                } else {
                    0.0
                }
            }),
            "sph_j0(t)",
        );
        check(
            t.sph_j1(),
            series(|k| {
                let m = k.div_ceil(2);
                if k % 2 == 1 {
                    -sign(m) * 2.0 * m as f64 / factorial(2 * m + 1)
                } else {
                    0.0
                }
            }),
            "sph_j1(t)",
        );
        check(
            t.sph_j2(),
            series(|k| {
                let m = (k + 2) / 2;
                if k % 2 == 0 && m >= 2 {
                    sign(m) * 4.0 * (m * (m - 1)) as f64 / factorial(2 * m + 1)
                } else {
                    0.0
                }
            }),
            "sph_j2(t)",
        );
    }

    /// A series with all coefficients nonzero, for the identities.
    fn general(x0: f64) -> T10 {
        T10::new([x0, 1.0, -0.3, 0.2, 0.05, -0.1, 0.03, 0.02, -0.01, 0.005])
    }

    #[test]
    fn identities_order_10() {
        for x0 in [0.7, -1.3, 0.05, 2.9] {
            let x = general(x0);
            let check = |got: T10, want: T10, what: &str| {
                assert_series(
                    &got.coeffs(),
                    &want.coeffs(),
                    REL,
                    1.0,
                    &format!("{what} at {x0}"),
                )
            };
            let (s, c) = x.sin_cos();
            check(s * s + c * c, T10::one(), "sin^2 + cos^2");
            check(x.sin(), s, "sin = sin_cos.0");
            check(x.cos(), c, "cos = sin_cos.1");
            check(x.tan(), s / c, "tan = sin/cos");
            check(x.atan2(T10::one()), x.atan(), "atan2(x, 1) = atan");
            check(s.atan2(c), x, "atan2(sin x, cos x)");
            check(x.sinh().asinh(), x, "asinh(sinh x)");
            check((x * 0.3).tanh().atanh(), x * 0.3, "atanh(tanh x)");
            check(
                x.cosh() * x.cosh() - x.sinh() * x.sinh(),
                T10::one(),
                "cosh^2 - sinh^2",
            );
            check(x.tanh(), x.sinh() / x.cosh(), "tanh = sinh/cosh");
            check(x.exp_m1() + 1.0, x.exp(), "exp_m1 + 1 = exp");
            check(x.exp2(), (x * LN_2).exp(), "exp2");
            let p = x * x + 0.5; // positive constant term
            check(p.ln().exp(), p, "exp(ln x)");
            check(x.exp().ln(), x, "ln(exp x)");
            check(p.sqrt() * p.sqrt(), p, "sqrt(x)^2");
            check(p.sqrt().powi(2), p, "sqrt(x).powi(2)");
            check(p.cbrt().powi(3), p, "cbrt(x)^3");
            if x0.abs() > 0.5 {
                // (For small |x0| cubing back is ill-conditioned: cbrt's coefficients grow like
                // 1/|x0|^k and cancel.)
                check(x.cbrt().powi(3), x, "cbrt(x)^3 (any sign)");
            }
            check(p.powf(2.5).powf(0.4), p, "(x^2.5)^0.4");
            check(p.powf(-1.5) * p.powf(1.5), T10::one(), "x^-1.5 x^1.5");
            check(p.powi(-3) * p.powi(3), T10::one(), "x^-3 x^3");
            check(x.powi(5), x * x * x * x * x, "x^5");
            check(x.powi(2), x * x, "x^2");
            check(x.powf(3.0), x * x * x, "x.powf(3)");
            check(p.log10(), p.ln() / LN_10, "log10");
            check(p.log2(), p.ln() / LN_2, "log2");
            check(p.log(7.0), p.ln() / 7f64.ln(), "log(7)");
            check((p - 1.0).ln_1p(), p.ln(), "ln_1p(x - 1)");
            check(x.recip() * x, T10::one(), "x (1/x)");
            check((x / p) * p, x, "(x/p) p");
            let u = x * 0.2; // |u_0| < 1
            check(u.asin().sin(), u, "sin(asin x)");
            check(u.acos().cos(), u, "cos(acos x)");
            check(u.asin() + u.acos(), T10::from(PI / 2.0), "asin + acos");
            check((p + 1.0).acosh().cosh(), p + 1.0, "cosh(acosh x)");
            check(
                (p + 1.0).acosh(),
                ((p + 1.0) + ((p + 1.0) * (p + 1.0) - 1.0).sqrt()).ln(),
                "acosh = ln(x + sqrt(x^2-1))",
            );
            check(x.mul_add(p, x), x * p + x, "mul_add");
            check(x.sph_j0() * x, x.sin(), "j0 x = sin x");
        }
    }

    #[test]
    fn large_arguments_stay_finite() {
        let big = |x0: f64| T10::new([x0, 1.0, 0.5, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]);
        for x in [big(800.0), big(-800.0), big(1e200), big(-1e300)] {
            for (name, f) in [
                ("tanh", x.tanh()),
                ("atan", x.atan()),
                ("asinh", x.asinh()),
                ("atan2", x.atan2(x * 0.5)),
            ] {
                assert!(
                    f.coeffs().iter().all(|c| c.is_finite()),
                    "{name}({}) = {f}",
                    x.re()
                );
            }
        }
        assert_eq!(big(800.0).tanh().re(), 1.0);
        // asinh(x) ~ ln(2x) for large x: derivative 1/x.
        let a = big(1e200).asinh().coeffs();
        assert_series(
            &a[..2],
            &[(2e200f64).ln(), 1e-200],
            1e-15,
            0.0,
            "asinh(1e200)",
        );
        // atan2 with both arguments ~1e300: x^2 + y^2 would overflow.
        let y = T10::new([1e300, 2e299, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]);
        let z = T10::new([1e300, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]);
        let r = y.atan2(z).coeffs();
        // d atan2 = x y' / (x^2 + y^2) = 1e300 2e299 / 2e600.
        assert_series(
            &r[..2],
            &[PI / 4.0, 0.1],
            1e-15,
            0.0,
            "atan2(1e300 + 2e299 t, 1e300)",
        );
        // acosh near 1 keeps its digits: the derivative is 1/sqrt(x^2 - 1) = 1/sqrt(d (2 + d)) with
        // d = x - 1 exact (x = 1 + 1e-12 rounded), where x^2 - 1 in f64 would lose 4 digits.
        let x = 1.0 + 1e-12;
        let d = x - 1.0;
        let a = T10::variable(x).acosh().coeffs();
        let want = 1.0 / (d * (2.0 + d)).sqrt();
        assert_series(
            &a[..2],
            &[x.acosh(), want],
            1e-15,
            0.0,
            "acosh(1 + 1e-12 + t)",
        );
        // asin near 1 likewise: 1 - x^2 = (1 - x)(1 + x).
        let x = 1.0 - 2f64.powi(-40);
        let d = 1.0 - x;
        let a = T10::variable(x).asin().coeffs();
        let want = 1.0 / (d * (2.0 - d)).sqrt();
        assert_series(
            &a[..2],
            &[x.asin(), want],
            1e-15,
            0.0,
            "asin(1 - 2^-40 + t)",
        );
    }

    #[test]
    fn domain_errors_give_nan() {
        let all_nan = |x: Taylor<6>, what: &str| {
            assert!(x.coeffs().iter().all(|c| c.is_nan()), "{what}: {x}")
        };
        let v = Taylor::<6>::variable;
        all_nan(v(-1.0).ln(), "ln(-1)");
        all_nan(v(-1.0).log2(), "log2(-1)");
        all_nan(v(-1.0).log10(), "log10(-1)");
        all_nan(v(-1.0).log(3.0), "log_3(-1)");
        all_nan(v(-2.0).ln_1p(), "ln_1p(-2)");
        all_nan(v(-1.0).sqrt(), "sqrt(-1)");
        all_nan(v(-2.0).powf(0.5), "(-2)^0.5");
        all_nan(v(2.0).asin(), "asin(2)");
        all_nan(v(-2.0).acos(), "acos(-2)");
        all_nan(v(0.5).acosh(), "acosh(0.5)");
        all_nan(v(-2.0).acosh(), "acosh(-2)");
        all_nan(v(1.5).atanh(), "atanh(1.5)");
        all_nan(v(f64::INFINITY).sin(), "sin(inf)");
        all_nan(v(f64::NAN).exp(), "exp(NaN)");
        all_nan(v(f64::NAN).powi(3), "NaN^3");
        // Edges that are not NaN in the constant term do not panic either.
        let z = v(0.0);
        assert_eq!(z.ln().re(), f64::NEG_INFINITY);
        assert_eq!(z.sqrt().re(), 0.0);
        assert_eq!(z.recip().re(), f64::INFINITY);
        assert_eq!(z.powi(-2).re(), f64::INFINITY);
        assert_eq!(z.powf(0.5).re(), 0.0);
        assert!(z.powf(0.5).coeffs()[1].is_nan());
        assert_eq!(z.atan2(z).re(), 0.0);
        assert_eq!(v(1.0).asin().re(), PI / 2.0);
        assert!((v(1.0) % v(0.0)).re().is_nan());
        assert_eq!(z.powf(0.0), 1.0);
        assert_eq!(v(f64::NAN).powi(0).coeffs(), Taylor::<6>::one().coeffs());
    }

    #[test]
    fn small_orders() {
        // Taylor<1> is f64 arithmetic; Taylor<2> is a first-order dual number.
        let x = Taylor::<1>::variable(0.7);
        assert_eq!(x.coeffs(), [0.7]);
        assert_eq!(<Taylor<1> as DualNum>::NDERIV, 0);
        assert_eq!((x.sin() * x.exp()).re(), 0.7f64.sin() * 0.7f64.exp());
        assert_eq!(x.sph_j2().re(), x.sph_j2().coeffs()[0]);
        let y = Taylor::<2>::variable(0.7).atan2(Taylor::<2>::constant(2.0));
        let d = num_dual::Dual64::from_re(0.7)
            .derivative()
            .atan2(2.0.into());
        assert_series(&y.coeffs(), &[d.re, d.eps], REL, 1.0, "Taylor<2> atan2");
        assert_eq!(<Taylor<7> as DualNum>::NDERIV, 6);
    }

    /// `[j0, j1, j2]` of `general(a0)` to order 9, from mpmath at 60 digits (`mpmath.taylor` of the
    /// sin/cos closed forms composed with the polynomial).
    #[rustfmt::skip]
    const SPH_REFERENCE: [(f64, [[f64; 10]; 3]); 6] = [
    (0.05, [
        [0.99958338541356658, -0.016662500372006588, -0.16154293515504958, 0.098258681768733206, -0.075612210351395455, -3.6039251597365383e-3, 0.041795897733610644, -0.028992801263181563, 1.8629713262843859e-3, 9.1308429021795442e-3],
        [0.016662500372006588, 0.33308337053330311, -0.10492352320942171, 0.0363122050855456, 0.044475638855005752, -0.061350186298413055, 0.017442154380324194, 0.015220170901532913, -0.014952966059860393, 6.8976759892138032e-3],
        [1.6663690682862544e-4, 6.664285962289062e-3, 0.064595964706468238, -0.039576343404256569, 0.029064786989194643, 2.9213855306627217e-3, -0.01852920772688491, 0.012486351351035094, -5.5206553006000145e-4, -4.4114260221850693e-3],
    ]),
    (1.0, [
        [0.84147098480789651, -0.30116867893975679, -0.029216209782264431, 0.041022781443398359, -0.094666096901165509, 0.050491320603973134, 0.0155545023631178, -0.034354275623998516, 0.014209507784931351, 6.8204990465485849e-4],
        [0.30116867893975679, 0.23913362692838293, -0.16028937553701941, 0.078776850337469267, -6.2592534109706459e-3, -0.046934350065331615, 0.034967145640694591, -4.4280148630358952e-3, -9.6795230201311895e-3, 9.9413980735193176e-3],
        [0.062035052011373861, 0.11506352290563521, 5.5050502511088863e-3, -0.017513825073925571, 0.037311761805294918, -0.022489255403391321, -5.0933611757040667e-3, 0.014447046599874805, -7.1158078385428412e-3, 2.3888341027993378e-4],
    ]),
    (1.99, [
        [0.45900168911619357, -0.43519341496254227, 0.11974733820330019, -0.041029882245348188, -0.063362483699262252, 0.077667612479290487, -0.019318331992819453, -0.020864857901926108, 0.018420789510132242, -8.111615149177598e-3],
        [0.43519341496254227, 0.02162137257092496, -0.12505357869892583, 0.078406281042630075, -0.052989713584432733, -5.4410174873309224e-3, 0.0315562522562325, -0.021068745793837758, 1.5632607803418418e-3, 6.8171720799477002e-3],
        [0.19706878570170935, 0.1381047933016739, -0.060074459806585759, 0.018519974340491249, 0.017159886343408782, -0.031610589661253076, 0.012724520934736935, 5.4524118624956777e-3, -8.5292767431846733e-3, 4.8767016188805678e-3],
    ]),
    (2.01, [
        [0.45029381259960256, -0.43557844014813674, 0.12223231736062819, -0.042592738638823138, -0.06229622904598467, 0.077767041316650341, -0.019946445136848267, -0.020441385999579118, 0.018387161682559522, -8.2467617122917918e-3],
        [0.43557844014813674, 0.016882429367625655, -0.12343939055183725, 0.077876136202633586, -0.053633156330025948, -4.5019311309904483e-3, 0.031253695693118019, -0.021277392598975057, 1.7993852000824636e-3, 6.6971919367683719e-3],
        [0.1998232622483628, 0.1373347651505803, -0.061057876665884757, 0.019188485128523293, 0.016525083765267279, -0.031531678664719108, 0.013025365418109858, 5.1908214580332495e-3, -8.4845414654551155e-3, 4.9406603098117243e-3],
    ]),
    (3.0, [
        [0.047040002686622407, -0.34567749976235595, 0.19540908183951423, -0.099728026591422285, -5.1954999917071051e-4, 0.060720208261221765, -0.04067328106440717, 2.9379377723959552e-3, 0.011498747972536485, -0.011423946392018964],
        [0.34567749976235595, -0.1834116638216149, -0.018269418376115662, 0.032028047311511194, -0.063901479248031742, 0.036208072257908871, 8.5790973675934579e-3, -0.0231527209854038, 0.01114832190232364, -5.4962343026609957e-4],
        [0.29863749707573355, 0.047040002686622407, -0.079564917880816449, 0.040232436224970467, -0.017817774588497677, -0.015572322831307707, 0.020993629221566251, -8.2585743509443984e-3, -3.2475356859365485e-3, 5.7911970752167497e-3],
    ]),
    (-7.5, [
        [0.12506666356996518, -0.029542487235341417, -0.057609583912425688, 0.032814930321345408, -0.027948144571293197, -2.504174002530532e-3, 0.018225292955939266, -0.012038245978157922, -2.9377906954296149e-4, 4.7767855078328743e-3],
        [0.029542487235341417, 0.13294466016605623, -0.036403487205607342, 4.2751924151063618e-3, 0.025110389369540346, -0.028415259741187075, 5.0295632520061402e-3, 9.8364189384934963e-3, -8.235595063835849e-3, 2.7292447284820547e-3],
        [-0.13688365846410175, -0.025210976150299282, 0.065343196805681994, -0.031618840230038459, 0.016215250663676404, 0.012256814960841896, -0.017701219018706978, 7.1249053739609617e-3, 2.978526531052012e-3, -4.9880180007081092e-3],
    ]),
    ];

    #[test]
    fn spherical_bessel_order_10_against_mpmath() {
        for (a0, want) in SPH_REFERENCE {
            let x = general(a0);
            for (n, got) in [x.sph_j0(), x.sph_j1(), x.sph_j2()].into_iter().enumerate() {
                let what = format!("j{n}(general({a0}))");
                assert_series(&got.coeffs(), &want[n], REL, 1e-2, &what);
            }
        }
        // The series branch and the closed forms agree where they meet.
        for a0 in [1.99, 2.0, 2.01, 2.5] {
            let x = general(a0);
            let check = |series: T10, closed: T10, what: &str| {
                let what = format!("{what} at {a0}");
                assert_series(&series.coeffs(), &closed.coeffs(), REL, 1e-2, &what)
            };
            check(x.sph_series(0), x.sph_j0_closed(), "j0");
            check(x.sph_series(1), x.sph_j1_closed(), "j1");
            check(x.sph_series(2), x.sph_j2_closed(), "j2");
        }
    }

    /// Functions of `general(x0)` (with `p = x^2 + 1/2`) to order 9, from mpmath at 60 digits
    /// (`mpmath.taylor` of the composed function; real branches).
    #[rustfmt::skip]
    const MPMATH_REFERENCE: [(f64, &str, [f64; 10]); 54] = [
        (0.7, "cbrt", [0.88790400174260069, 0.42281142940123845, -0.32818220472572319, 0.36515823071342033, -0.37351234417020363, 0.44281580607663032, -0.60714837615345614, 0.86796449445939647, -1.2546487622108507, 1.8571504850379281]),
        (0.7, "recip", [1.4285714285714287, -2.0408163265306125, 3.5276967930029161, -6.3223656809662655, 11.024870589635274, -19.117459561917235, 33.237243228343888, -57.822734557532886, 100.54741496838193, -174.84536847155775]),
        (0.7, "div", [0.70707070707070707, 0.010203040506070874, -0.73170228970657514, 1.4593212811700105, -1.9811687763695498, 1.7176796177581545, -0.2451096275046018, -2.3420654755886681, 5.2671830135258145, -7.0833452159782407]),
        (0.7, "sqrt", [0.99498743710661992, 0.70352647068144843, 0.042739486891326128, -0.19102588965756311, 0.41556146607446575, -0.36602888588293608, 0.14824778249468175, 0.07510712551989149, -0.23135221222004721, 0.33013384699613808]),
        (0.7, "powf(2.5)", [0.97518718710819806, 3.4476314695744376, 5.0848832973333807, 3.103526622385989, 1.2538391648436795, 1.5037014676622307, 0.88668568269563715, -0.92385012474180058, 0.35312052687187226, 0.64245654570523574]),
        (0.7, "powf(-1.3)", [1.0131511623677542, -1.8625607227366795, 2.2573805931118861, -1.776316128103626, -0.30304538618805517, 4.0000998277970515, -8.1161916617119076, 10.360911499285257, -7.9433486572453064, -1.2053316029878238]),
        (0.7, "powi(5)", [0.16806999999999995, 1.2004999999999997, 3.0698499999999995, 3.0820999999999998, 0.83072500000000022, 0.87434999999999999, 1.413015, -0.85218999999999983, -0.18407000000000013, 1.0898525]),
        (0.7, "powi(-3)", [2.9154518950437323, -12.494793835901711, 39.447849110489689, -108.91720286615275, 275.50656128459606, -656.26081455370302, 1.4973399949104929e+3, -3.3068144720884927e+3, 7.1182449066790418e+3, -1.5009690745680102e+4]),
        (0.7, "exp", [2.0137527074704764, 2.0137527074704764, 0.40275054149409531, 0.13425018049803181, 0.37590050539448897, -0.013425018049803176, -0.12037766184656849, 0.083299040566159708, 0.043605737198908315, -0.028796308557620149]),
        (0.7, "exp_m1", [1.0137527074704764, 2.0137527074704764, 0.40275054149409531, 0.13425018049803181, 0.37590050539448897, -0.013425018049803176, -0.12037766184656849, 0.083299040566159708, 0.043605737198908315, -0.028796308557620149]),
        (0.7, "exp2", [1.624504792712471, 1.1260209168747677, 0.052442836829204588, 0.081221406781209075, 0.18199778601579646, -0.058545646441879156, -0.043797948933629234, 0.051556822944269921, 6.5519142718483009e-3, -0.011428154657068167]),
        (0.7, "ln", [-0.010050335853501504, 1.4141414141414141, -0.41403938373635335, -0.2090544598451956, 1.0229393103558697, -1.4589110657318562, 1.2526014671200892, -0.48739337617512657, -0.61928249183297993, 1.7890485072760084]),
        (0.7, "ln_1p", [0.688134638736401, 0.70351758793969847, 0.043988788161915149, -0.24978371990927764, 0.4350741529512372, -0.31835262399069252, 0.012948017864663092, 0.22147794974600838, -0.26134043779586588, 0.16251127811780491]),
        (0.7, "log10", [-4.3648054024501119e-3, 0.61415381279247733, -0.17981501964732125, -0.090791198328033386, 0.44425689780947218, -0.63359702543493747, 0.54399790519417225, -0.21167225378905332, -0.2689509689423588, 0.77697389456722011]),
        (0.7, "sin", [0.64421768723769102, 0.76484218728448845, -0.55156149980419204, 0.21876004574745692, 0.021977507718567177, -0.20678135848016991, 0.13987075904573745, -5.5523139869002898e-3, -0.054687769490147494, 0.047330004822467208]),
        (0.7, "cos", [0.76484218728448845, -0.64421768723769102, -0.18915578747093693, 0.20797873327742349, -0.28436144886205086, 0.12187116515487401, 0.077581007593855724, -0.11778870110586454, 0.04528358556955015, 9.979814668998894e-3]),
        (0.7, "tan", [0.84228838046307937, 1.7094497158631171, 0.92701471789848102, 1.260565350733921, 1.168072805234479, 1.2745199405762514, 1.1893238206189995, 1.2693477327553587, 1.2979991739765477, 1.3361245420401624]),
        (0.7, "asin", [0.21157495975809559, 0.30684215479800651, -0.081941203949458227, 0.060782947617362817, 0.016132381722012686, -0.026737150809301798, 6.6291504964163602e-3, 6.362285227442533e-3, -1.8676050410571742e-3, 8.0003831413169467e-4]),
        (0.7, "acos", [1.359221367036801, -0.30684215479800651, 0.081941203949458227, -0.060782947617362817, -0.016132381722012686, 0.026737150809301798, -6.6291504964163602e-3, -6.362285227442533e-3, 1.8676050410571742e-3, -8.0003831413169467e-4]),
        (0.7, "atan", [0.61072596438920859, 0.67114093959731546, -0.51664339444169182, 0.37076952113429399, -0.091134320560491805, -0.18003724432914054, 0.30130360474312218, -0.25641265812767985, 0.10173490266874541, 0.099097556138125351]),
        (0.7, "atan2", [0.61545565885085244, 6.8022583497721675e-3, -0.48785083390083995, 0.97760649125259254, -1.4984533444995952, 1.8298542138811966, -1.7774515508520917, 1.1695027859282634, 0.23127631953567862, -2.7229046420388364]),
        (0.7, "sinh", [0.75858370183953345, 1.255169005630943, 2.7411492304838425e-3, 0.23265352484615242, 0.091943760630905306, 0.021427324856611617, -0.056271324637818678, 0.031394639644466777, 0.031654963380547536, -0.019168876442500667]),
        (0.7, "cosh", [1.255169005630943, 0.75858370183953345, 0.40000939226361147, -0.098403344348120609, 0.28395674476358366, -0.034852342906414793, -0.064106337208749808, 0.051904400921692931, 0.01195077381836078, -9.6274321151194816e-3]),
        (0.7, "tanh", [0.60436777711716347, 0.63473958998245862, -0.57403803204069586, 0.37738299058793942, -0.058849468798349345, -0.23944933589704693, 0.32658157035994551, -0.19455495646560065, -0.017576644902236272, 0.17709793781915563]),
        (0.7, "asinh", [0.65266656608235575, 0.81923192051904048, -0.43820660446555386, 0.2780785785373971, -8.4524095376738429e-3, -0.16009120231844781, 0.1670743249930876, -0.091486240084382697, 9.9487746759651084e-3, 0.066207234195618957]),
        (0.7, "acosh", [1.3111650524067854, 0.8137197260571819, -0.045817706042178771, -0.23266953761757573, 0.53729820568575704, -0.53306182800672426, 0.25044750369684862, 0.097399312534724122, -0.36166132030119426, 0.50726186008780825]),
        (0.7, "atanh", [0.21317134656485977, 0.3138403598702793, -0.073467995949547441, 0.062024804479528064, 0.017453895530877919, -0.023316422547711566, 4.4759230220928607e-3, 6.6655504732670535e-3, -7.6104627920605809e-4, 2.3020836567059533e-4]),
        (-2.9, "cbrt", [-1.4260431471424087, 0.16391300541866767, -0.030333326290121257, 0.025087561502269682, 0.015008882557321401, -0.014413871049205551, 1.3356564441041509e-3, 4.9283306791738493e-3, -1.058416546683645e-3, 1.0689905457800916e-4]),
        (-2.9, "recip", [-0.34482758620689656, -0.11890606420927468, -5.33027184386404e-3, -0.013318610283607226, -0.018186938235395787, 4.5793261693584472e-3, 2.9830864916493477e-3, -4.3533572367060253e-3, -1.0343646245416055e-3, 6.4644101464839283e-4]),
        (-2.9, "div", [-0.32547699214365882, -0.099637099262987783, 1.5613673118177346e-3, -0.010188319167644236, -0.013876127259353973, 5.8784509917999864e-3, 2.3787923336289285e-3, -3.8187544714159366e-3, -3.4203240708387106e-4, 6.2251717781743415e-4]),
        (-2.9, "sqrt", [2.9849623113198598, -0.97153655475057167, 0.30086087116945892, -0.19688780107407922, -0.045743400950337236, 0.098759856388797347, -0.030711005185708073, -0.01894702590147894, 0.010211315896857072, -5.1618491557080289e-3]),
        (-2.9, "powf(2.5)", [236.97048646729213, -385.64220581096925, 370.45919501444079, -315.33784745972157, 196.8681995734451, -59.185311800646206, -18.816916421774923, 35.383932221193058, -26.798028421972766, 9.5778159192058493]),
        (-2.9, "powf(-1.3)", [0.058231635075096337, 0.0492779493228088, 0.013609746110621947, 6.513834328192269e-3, 9.9699753829584484e-3, 1.6786658612665596e-3, -1.8909229970642093e-3, 1.4954077043380653e-3, 1.4128540097738165e-3, -2.4713249139265684e-4]),
        (-2.9, "powi(5)", [-205.11148999999997, 353.64049999999996, -349.98214999999996, 301.16209999999997, -192.01407499999999, 61.080749999999997, 16.086614999999998, -34.231389999999998, 26.565189999999999, -9.8847475000000003]),
        (-2.9, "powi(-3)", [-0.041002091106646443, -0.042415956317220459, -0.016527596771882456, -7.74347581439229e-3, -0.010019637063126262, -3.5626222474061857e-3, 9.8440657616285883e-4, -1.2090349495775049e-3, -1.6562967941553827e-3, -7.4869911588082401e-5]),
        (-2.9, "exp", [0.055023220056407234, 0.055023220056407234, 0.011004644011281447, 3.6682146704271501e-3, 0.010271001077196018, -3.6682146704271488e-4, -3.2891658211496771e-3, 2.276039864555512e-3, 1.1914710603325515e-3, -7.8682234253500863e-4]),
        (-2.9, "exp_m1", [-0.94497677994359277, 0.055023220056407234, 0.011004644011281447, 3.6682146704271501e-3, 0.010271001077196018, -3.6682146704271488e-4, -3.2891658211496771e-3, 2.276039864555512e-3, 1.1914710603325515e-3, -7.8682234253500863e-4]),
        (-2.9, "exp2", [0.13397168281703665, 0.092862094219500228, 4.3249211287192217e-3, 6.6982680482442864e-3, 0.015009219899437243, -4.8282152263357814e-3, -3.6119837558469393e-3, 4.2518522330801018e-3, 5.4033141952560382e-4, -9.4247127972109623e-4]),
        (-2.9, "ln", [2.1871742414827179, -0.65095398428731764, 0.095649096023207501, -0.0892950456110566, -0.068001398770629659, 0.054393904339022028, -1.2129988172510549e-4, -0.021655359678271771, 3.2424966115599076e-3, 7.1098817156287291e-4]),
        (-2.9, "ln_1p", [2.2935443483418966, -0.58526740665993947, 0.10521942691081489, -0.082604169310000451, -0.056609123137910366, 0.053543904722234909, -2.7123916995501564e-3, -0.019313702541562391, 4.3686960319233042e-3, 1.8367042036831964e-4]),
        (-2.9, "log10", [0.94987770403687476, -0.28270572334891814, 0.041539874601913287, -0.038780345570181067, -0.029532632247787033, 0.023622972503610613, -5.2679869288730415e-5, -9.4048032119036089e-3, 1.4081983859904597e-3, 3.0877823960823822e-4]),
        (-2.9, "sin", [-0.23924932921398241, -0.9709581651495905, 0.41091211415186835, -0.10414007093584775, -0.145544269423075, 0.23936340558729572, -0.091099098501616252, -0.047144823930609393, 0.06908062992104926, -0.038027308158357377]),
        (-2.9, "cos", [-0.9709581651495905, 0.23924932921398241, 0.41370428381060053, -0.28331247190441106, 0.24527802608987989, -0.017784014641325553, -0.1314670918043807, 0.10808502151254661, -0.016407980483694862, -0.029893977513065422]),
        (-2.9, "tan", [0.24640539397196635, 1.06071561817848, -0.05684863566405779, 0.4732973709574392, -4.9583096932923485e-3, 0.23394371004722264, -0.055897415143255013, 0.14031876177731225, -0.016961330807697164, 0.074347081169805317]),
        (-2.9, "asin", [-1.055202320548806, 0.60845543573612737, -0.50916531999917872, 0.70589092283553269, -1.040343996940021, 1.8654091649822271, -3.700183429077773, 7.6490577398039276, -16.290025082281617, 35.609251516301635]),
        (-2.9, "acos", [2.6259986473437026, -0.60845543573612737, 0.50916531999917872, -0.70589092283553269, 1.040343996940021, -1.8654091649822271, 3.700183429077773, -7.6490577398039276, 16.290025082281617, -35.609251516301635]),
        (-2.9, "atan", [-1.2387368592520111, 0.10626992561105208, 8.6958387588214969e-4, 0.011296761487281272, 0.015378145571581075, -5.4044516906243661e-3, -2.5767918124748867e-3, 4.001230302116665e-3, 5.852116880527214e-4, -6.2658447418590524e-4]),
        (-2.9, "atan2", [-0.31466326165590854, -0.090093065795273478, 4.0536259329708073e-3, -9.1289104461128031e-3, -0.012033027122584532, 6.0950734820811349e-3, 1.9154174361708512e-3, -3.5356876872416221e-3, -7.8378677777195194e-5, 5.4309419123013967e-4]),
        (-2.9, "sinh", [-9.059561074693326, 9.1145842947497333, -7.2641558257715829, 6.0598825638162334, -3.5085326042203935, 1.0296848268682519, 0.141729230559476, -0.37417250587161782, 0.36116501008995804, -0.17499341938366651]),
        (-2.9, "cosh", [9.1145842947497333, -9.059561074693326, 7.2751604697828644, -6.0562143491458062, 3.5188036052975895, -1.0300516483352947, -0.14501839638062567, 0.37644854573617333, -0.35997353902962548, 0.1742065970411315]),
        (-2.9, "tanh", [-0.99396316735058315, 0.012037221950396633, 8.3533886707992114e-3, 3.1086311578430509e-3, 3.2167303218893656e-3, 2.2613312818499908e-3, -3.8374889904746873e-4, -1.1323339739843342e-4, 8.1064330078213997e-4, 1.0980274801256701e-4]),
        (-2.9, "asinh", [-1.786340199816898, 0.3259906833194042, -0.047564846779760035, 0.04476563547211271, 0.034137150632160165, -0.027129233003346137, 5.4487033660848334e-5, 0.010839556362811984, -1.5961836096811093e-3, -3.5156961413676093e-4]),
        (-2.9, "acosh", [2.9841361384395668, -0.58827008805880582, 0.10398833041526426, -0.083092849784667085, -0.057289905056801796, 0.053300415960136225, -2.5934071374895818e-3, -0.019378144450899233, 4.2468593336850426e-3, 1.9034244214556818e-4]),
        (-2.9, "atanh", [-1.3330796296965247, 1.2340600575894688, -1.6951446936686596, 3.0907037849878547, -5.9765144007924024, 12.4843271484816, -27.350101935537071, 61.60781205400649, -141.57908594470947, 330.54576167973189]),
    ];

    fn by_name(name: &str, x: T10) -> T10 {
        let p = x * x + 0.5;
        match name {
            "cbrt" => x.cbrt(),
            "recip" => x.recip(),
            "div" => x / p,
            "sqrt" => p.sqrt(),
            "powf(2.5)" => p.powf(2.5),
            "powf(-1.3)" => p.powf(-1.3),
            "powi(5)" => x.powi(5),
            "powi(-3)" => x.powi(-3),
            "exp" => x.exp(),
            "exp_m1" => x.exp_m1(),
            "exp2" => x.exp2(),
            "ln" => p.ln(),
            "ln_1p" => p.ln_1p(),
            "log10" => p.log10(),
            "sin" => x.sin(),
            "cos" => x.cos(),
            "tan" => x.tan(),
            "asin" => (x * 0.3).asin(),
            "acos" => (x * 0.3).acos(),
            "atan" => x.atan(),
            "atan2" => x.atan2(p),
            "sinh" => x.sinh(),
            "cosh" => x.cosh(),
            "tanh" => x.tanh(),
            "asinh" => x.asinh(),
            "acosh" => (p + 1.0).acosh(),
            "atanh" => (x * 0.3).atanh(),
            _ => unreachable!("{name}"),
        }
    }

    #[test]
    fn general_series_order_10_against_mpmath() {
        for (x0, name, want) in MPMATH_REFERENCE {
            let got = by_name(name, general(x0));
            assert_series(
                &got.coeffs(),
                &want,
                REL,
                1e-300,
                &format!("{name}(general({x0}))"),
            );
        }
    }

    fn f<D: DualNum<Primitive = f64> + Copy>(x: D) -> D {
        (x.sin() * x.exp() + x.sqrt()).atan2(x * 2.0)
    }

    fn g<D: DualNum<Primitive = f64> + Copy>(x: D) -> D {
        let y = x.powi(3) - x.ln_1p() * x.cosh();
        if y > 0.0 {
            y.sqrt() * x.tanh()
        } else {
            (-y).cbrt() / (x * x + 1.0)
        }
    }

    #[test]
    fn generic_code_matches_third_derivative() {
        for x0 in [0.4, 1.3, 3.0] {
            let (f0, f1, f2, f3) = third_derivative(f, x0);
            let t = f(Taylor::<4>::variable(x0)).derivatives();
            assert_series(&t, &[f0, f1, f2, f3], REL, 1e-2, &format!("f at {x0}"));
            let (g0, g1, g2, g3) = third_derivative(g, x0);
            let t = g(Taylor::<4>::variable(x0)).derivatives();
            assert_series(&t, &[g0, g1, g2, g3], REL, 1e-2, &format!("g at {x0}"));
        }
    }

    #[test]
    fn implicit_derivative_gives_the_inverse_series() {
        // y^3 + y = t: y(t) = sum_k (-1)^k C(3k, k) / (2k+1) t^(2k+1) = t - t^3 + 3t^5 - 12t^7 ...
        let t = Taylor::<8>::variable(0.0);
        let y: Taylor<8> = implicit_derivative(
            |y: Dual<Taylor<8>>, t: &Dual<Taylor<8>>| y.powi(3) + y - *t,
            0.0,
            &t,
        );
        assert_series(
            &y.coeffs(),
            &[0.0, 1.0, 0.0, -1.0, 0.0, 3.0, 0.0, -12.0],
            REL,
            1.0,
            "y(t)",
        );
        // Around t = 2 (y = 1): y' = 1/4, y'' = -3/32 (from 3y^2 y' + y' = 1).
        let t = Taylor::<8>::variable(2.0);
        let y: Taylor<8> = implicit_derivative(
            |y: Dual<Taylor<8>>, t: &Dual<Taylor<8>>| y.powi(3) + y - *t,
            1.0,
            &t,
        );
        let c = y.coeffs();
        assert_series(&c[..3], &[1.0, 0.25, -3.0 / 64.0], REL, 1.0, "y(2+t)");
        let back = y.powi(3) + y;
        assert_series(&back.coeffs(), &t.coeffs(), REL, 1.0, "y^3 + y = t");
    }

    #[test]
    fn traits_follow_num_dual_conventions() {
        let a = Taylor::<3>::new([1.0, 2.0, 3.0]);
        let b = Taylor::<3>::new([1.0, -5.0, 0.5]);
        // Comparisons look at the constant term only.
        assert_eq!(a, b);
        assert!(a == 1.0 && a < 2.0 && a > 0.5 && a <= b);
        assert!(Taylor::<3>::new([0.0, 1.0, 0.0]).is_zero());
        assert!(a.is_one());
        assert_eq!(format!("{a}"), "1 + 2t + 3t^2");
        assert_eq!(format!("{:.1}", b), "1.0 + -5.0t + 0.5t^2");
        assert_eq!(Taylor::<3>::from(2.5).coeffs(), [2.5, 0.0, 0.0]);
        assert_eq!(
            Taylor::<3>::from_f64(0.25).unwrap().coeffs(),
            [0.25, 0.0, 0.0]
        );
        assert_eq!(
            Taylor::<3>::from_i128(-7).unwrap().coeffs(),
            [-7.0, 0.0, 0.0]
        );
        assert_eq!(
            Taylor::<3>::from_f32(1.5).unwrap().coeffs(),
            [1.5, 0.0, 0.0]
        );
        assert_eq!(
            Taylor::<3>::from_str_radix("2.5", 10).unwrap().coeffs(),
            [2.5, 0.0, 0.0]
        );
        assert!(Taylor::<3>::from_str_radix("x", 10).is_err());
        assert_eq!(Taylor::<3>::default().coeffs(), [0.0; 3]);
        assert_eq!(Taylor::<3>::from_re(4.0).coeffs(), [4.0, 0.0, 0.0]);
        assert_eq!(Taylor::<3>::from_inner(&4.0).coeffs(), [4.0, 0.0, 0.0]);
        assert_eq!(Taylor::<3>::variable(4.0).coeffs(), [4.0, 1.0, 0.0]);
        assert_eq!(
            Taylor::<4>::new([1.0, 2.0, 3.0, 4.0]).derivatives(),
            [1.0, 2.0, 6.0, 24.0]
        );
        let n = Taylor::<3>::new([-2.0, 1.0, 1.0]);
        assert_eq!(n.abs().coeffs(), [2.0, -1.0, -1.0]);
        assert_eq!(n.signum().coeffs(), [-1.0, 0.0, 0.0]);
        assert_eq!(a.signum().coeffs(), [1.0, 0.0, 0.0]);
        assert!(n.is_negative() && a.is_positive());
        assert_eq!(a.abs_sub(&n).coeffs(), [3.0, 1.0, 2.0]);
        assert_eq!(n.abs_sub(&a).coeffs(), [0.0; 3]);
        let v = [a, b, n];
        assert_eq!(v.iter().sum::<Taylor<3>>().coeffs(), [0.0, -2.0, 4.5]);
        assert_eq!(v.into_iter().sum::<Taylor<3>>().coeffs(), [0.0, -2.0, 4.5]);
        assert_eq!(
            v.iter().product::<Taylor<3>>().coeffs(),
            (a * b * n).coeffs()
        );
        assert_eq!(
            v.into_iter().product::<Taylor<3>>().coeffs(),
            (a * b * n).coeffs()
        );
        // Remainder: the f64 remainder in the constant term, a - trunc(a0/b0) b above it.
        let r = Taylor::<3>::new([7.5, 1.0, 2.0]) % Taylor::<3>::new([2.0, 0.5, -1.0]);
        assert_eq!(r.coeffs(), [1.5, -0.5, 5.0]);
        let r = Taylor::<3>::new([-7.5, 1.0, 2.0]) % 2.0;
        assert_eq!(r.coeffs(), [-1.5, 1.0, 2.0]);
        let mut r = Taylor::<3>::new([7.5, 1.0, 2.0]);
        r %= Taylor::<3>::new([2.0, 0.5, -1.0]);
        assert_eq!(r.coeffs(), [1.5, -0.5, 5.0]);
        // f64 on the left.
        assert_eq!((2.0 + a).coeffs(), [3.0, 2.0, 3.0]);
        assert_eq!((2.0 - a).coeffs(), [1.0, -2.0, -3.0]);
        assert_eq!((2.0 * a).coeffs(), [2.0, 4.0, 6.0]);
        assert_eq!((a * 2.0 / 2.0 + 1.0 - 1.0).coeffs(), a.coeffs());
        // Mappable / DualStruct.
        assert_eq!(a.map_dual(|x| x.re() * 2.0), 2.0);
        assert_eq!(DualStruct::re(&a), 1.0);
        assert_eq!(-(-a).coeffs()[2], 3.0);
    }
}
