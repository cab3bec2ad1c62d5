/* fx_runtime.c: the out-of-line parts of the fixed-point runtime (see fx_runtime.h). */
/* the runtime itself is never instrumented (FX_COUNT_OPS counts the emitted code's calls,
 * FX_CHECKED records their sites) */
#undef FX_COUNT_OPS
#define FX_RUNTIME_IMPL 1
#include "fx_runtime.h"

const int FX_RUNTIME_ROUNDING = FX_ROUNDING;
long fx_overflow_count = 0;
long fx_assume_count = 0;
const char *fx_site_file = 0;
int fx_site_line = 0;
const char *fx_first_overflow_file = 0, *fx_first_assume_file = 0;
int fx_first_overflow_line = 0, fx_first_assume_line = 0;
unsigned long long fx_op_calls[FX_OPC_N];
const int fx_op_calls_n = FX_OPC_N;
#define FX_OPC_NAME(f) #f,
const char *const fx_op_names[FX_OPC_N] = {FX_RUNTIME_FUNCTIONS(FX_OPC_NAME)};
#undef FX_OPC_NAME

static void overflow(void) {
#ifdef FX_CHECKED
  fx_note_overflow();
#endif
}

/* Exact long division for pre-shifts over 31 bits: q = round(a * 2^s / b). The integer
 * part |a| / |b| is shifted in bit by bit; the remainder stays below |b| < 2^32. */
int32_t fx_div_long(int32_t a, int32_t b, int s) {
  const int neg = (a < 0) != (b < 0);
  uint64_t n = a < 0 ? (uint64_t)(-(int64_t)a) : (uint64_t)a;
  const uint64_t d = b < 0 ? (uint64_t)(-(int64_t)b) : (uint64_t)b;
  uint64_t q = n / d, r = n % d;
  for (int i = 0; i < s; ++i) {
    if (q > ((uint64_t)1 << 40)) { /* already far beyond a word */
      overflow();
      return neg ? INT32_MIN : INT32_MAX;
    }
    r <<= 1;
    q <<= 1;
    if (r >= d) {
      r -= d;
      q |= 1;
    }
  }
  /* |a| 2^s / |b| = q + r / d; now the sign and the rounding of the exact quotient */
  int64_t v;
  if (!neg) {
    v = (int64_t)q;
#if FX_ROUNDING == FX_ROUND_NEAREST
    if (2 * r >= d)
      v += 1;
#endif
  } else {
    /* -(q + r/d): floor is -q - 1 when r > 0 */
    v = -(int64_t)q;
    if (r > 0) {
#if FX_ROUNDING == FX_ROUND_NEAREST
      if (2 * r >= d) /* -q - r/d rounds to -q - 1 when r/d >= 1/2 (ties away from zero) */
        v -= 1;
#else
      v -= 1;
#endif
    }
  }
  return fx_narrow(v);
}

/* floor(sqrt(y)) for y >= 0, exactly (bitwise method). */
static uint64_t isqrt64(uint64_t y) {
  uint64_t r = 0, bit = (uint64_t)1 << 62;
  while (bit > y)
    bit >>= 2;
  while (bit != 0) {
    if (y >= r + bit) {
      y -= r + bit;
      r = (r >> 1) + bit;
    } else {
      r >>= 1;
    }
    bit >>= 2;
  }
  return r;
}

/* sqrt(x 2^ex) / 2^er = sqrt(x 2^t), t = ex - 2 er. With Y = floor(x 2^(t+2)) and
 * R = floor(sqrt(Y)) = floor(2 sqrt(x 2^t)): nearest = floor((R + 1) / 2), floor = R / 2. */
int32_t fx_sqrt(int32_t x, int ex, int er) {
  if (x < 0) {
    overflow();
    return 0;
  }
  if (x == 0)
    return 0;
  const int u = ex - 2 * er + 2;
  uint64_t y;
  if (u >= 0) {
    if (u > 63 || (uint64_t)x > (UINT64_MAX >> u)) { /* Y must fit 64 bits */
      overflow();
      return INT32_MAX;
    }
    y = (uint64_t)x << u;
  } else {
    y = -u > 62 ? 0 : (uint64_t)x >> (-u);
  }
  uint64_t r = isqrt64(y);
  {
    /* floor(sqrt(y)) <= y / 2^32 + 2^30 (sqrt(y c) <= (y + c) / 2 with c = 2^62, over 2^31):
     * a bound that never acts, so this min changes nothing, but unlike the loop above it is
     * visible to an interval analyzer (Frama-C EVA), which then sees the result fit. */
    const uint64_t bound = ((y >> 31) + 2) / 2 + ((uint64_t)1 << 30);
    if (r > bound)
      r = bound;
  }
#if FX_ROUNDING == FX_ROUND_NEAREST
  return fx_narrow((int64_t)((r + 1) / 2));
#else
  return fx_narrow((int64_t)(r / 2));
#endif
}

/* Q-format helpers for the polynomial core: values at 2^-31 in int64_t. */
#define Q 31
/* round(a b 2^-31). The operands are kept below 2^31 in magnitude (they are values of
 * magnitude <= 1 at 2^-31; the clamp never acts and lets a sound analyzer see that a b
 * fits 64 bits). */
static int64_t q31(int64_t a) { return a > INT32_MAX ? INT32_MAX : a < -INT32_MAX ? -INT32_MAX : a; }
static int64_t qmul(int64_t a, int64_t b) {
  return fx_floor_shr64(q31(a) * q31(b) + ((int64_t)1 << (Q - 1)), Q);
}

/* sin and cos of r in [-pi/4, pi/4] (r at 2^-31), Horner in r^2 at 2^-31. */
static int64_t sin_core(int64_t r) {
  static const int64_t c[] = { /* (-1)^k / (2k+1)! at 2^-31, k = 5..1 */
      -54, 5918, -426088, 17895697, -357913941};
  const int64_t r2 = qmul(r, r);
  int64_t p = c[0];
  for (int i = 1; i < 5; ++i)
    p = qmul(p, r2) + c[i];
  /* sin r = r + r r^2 p */
  return r + qmul(r, qmul(r2, p));
}
static int64_t cos_core(int64_t r) {
  static const int64_t c[] = { /* (-1)^k / (2k)! at 2^-31, k = 6..1 */
      4, -592, 53261, -2982616, 89478485, -1073741824};
  const int64_t r2 = qmul(r, r);
  int64_t p = c[0];
  for (int i = 1; i < 6; ++i)
    p = qmul(p, r2) + c[i];
  /* cos r = 1 + r^2 p, p = -1/2 + r^2/24 - ... */
  return ((int64_t)1 << Q) + qmul(r2, p);
}

/* Reduce x 2^ex to r + k pi/2 with |r| <= pi/4 (at 2^-60, then 2^-31): r and the
 * quadrant k mod 4; 0 where the angle is outside the exact reduction (an overflow). */
static int reduce(int32_t x, int ex, int64_t *r_out, int *quadrant_out) {
  static const int64_t half_pi_60 = 1811004864519280711LL; /* pi/2 at 2^-60, rounded */
  const int sh = ex + 60;
  int64_t th;
  if (sh > 62) { /* |angle| may reach 8 rad: outside the exact reduction (fxscale refuses it) */
    overflow();
    return 0;
  }
  if (sh < 0) { /* |angle| < 2^-29: the angle itself at 2^-60, rounded */
    th = fx_scale64(x, -sh);
  } else
  {
    if ((x > 0 ? (int64_t)x : -(int64_t)x) > (INT64_MAX >> sh)) {
      overflow();
      return 0;
    }
    th = (int64_t)x * ((int64_t)1 << sh);
  }
  /* |th| < 2^63, so |angle| < 8 rad, and |k| <= 5 keeps k pi/2 inside 64 bits */
  /* k = round(th / (pi/2)): the truncated quotient, then the remainder brought into
   * [-pi/4, pi/4] (th + pi/4 itself would overflow above 8 - pi/4 rad) */
  int64_t k = th / half_pi_60;
  int64_t r60 = th - k * half_pi_60; /* |r60| < pi/2 */
  if (r60 > half_pi_60 / 2) {
    r60 -= half_pi_60;
    k += 1;
  } else if (r60 < -(half_pi_60 / 2)) {
    r60 += half_pi_60;
    k -= 1;
  }
  *r_out = fx_floor_shr64(r60 + ((int64_t)1 << 28), 29); /* to 2^-31 */
  *quadrant_out = (int)(((k % 4) + 4) % 4);
  return 1;
}

/* sin (quadrant q) of the reduced angle r, at price 2^er */
static int32_t trig_core(int64_t r, int quadrant, int er) {
  int64_t v;
  switch (quadrant) {
  case 0: v = sin_core(r); break;
  case 1: v = cos_core(r); break;
  case 2: v = -sin_core(r); break;
  default: v = -cos_core(r); break;
  }
  /* |sin|, |cos| <= 1: the clamp never acts beyond the core's few LSB of error, and lets a
   * sound analyzer see the bound; then from 2^-31 to the result's price 2^er */
  if (v > ((int64_t)1 << Q))
    v = (int64_t)1 << Q;
  if (v < -((int64_t)1 << Q))
    v = -((int64_t)1 << Q);
  return fx_narrow(fx_scale64(v, er + Q));
}

static int32_t trig(int32_t x, int ex, int er, int is_cos) {
  int64_t r = 0;
  int quadrant = 0;
  if (!reduce(x, ex, &r, &quadrant))
    return 0;
  return trig_core(r, is_cos ? (quadrant + 1) % 4 : quadrant, er); /* cos x = sin(x + pi/2) */
}

int32_t fx_sin(int32_t x, int ex, int er) { return trig(x, ex, er, 0); }
int32_t fx_cos(int32_t x, int ex, int er) { return trig(x, ex, er, 1); }
void fx_sincos(int32_t x, int ex, int es, int ec, int32_t *s, int32_t *c) {
  int64_t r = 0;
  int quadrant = 0;
  if (!reduce(x, ex, &r, &quadrant)) {
    *s = 0;
    *c = 0;
    return;
  }
  *s = trig_core(r, quadrant, es);
  *c = trig_core(r, (quadrant + 1) % 4, ec);
}

/* ---- atan2, asin, acos: CORDIC in 64-bit integers ----
 * atan(2^-i) 2^61 rounded to nearest, i = 0..61, and pi/2 2^61 (the sweeps of tests/runtime
 * hold every result against atan2l, asinl and acosl). */
static const int64_t cordic_atan[62] = {
  INT64_C(1811004864519280711), INT64_C(1069098597953152948), INT64_C(564882337777596249),
  INT64_C(286743094836456889), INT64_C(143927976672616092), INT64_C(72034151524184357),
  INT64_C(36025865417378411), INT64_C(18014032019027246), INT64_C(9007153442175927),
  INT64_C(4503593900760542), INT64_C(2251799097857775), INT64_C(1125899817364151),
  INT64_C(562949942236502), INT64_C(281474975312555), INT64_C(140737488180565),
  INT64_C(70368744155819), INT64_C(35184372086101), INT64_C(17592186044075),
  INT64_C(8796093022165), INT64_C(4398046511099), INT64_C(2199023255551),
  INT64_C(1099511627776), INT64_C(549755813888), INT64_C(274877906944),
  INT64_C(137438953472), INT64_C(68719476736), INT64_C(34359738368),
  INT64_C(17179869184), INT64_C(8589934592), INT64_C(4294967296),
  INT64_C(2147483648), INT64_C(1073741824), INT64_C(536870912),
  INT64_C(268435456), INT64_C(134217728), INT64_C(67108864),
  INT64_C(33554432), INT64_C(16777216), INT64_C(8388608),
  INT64_C(4194304), INT64_C(2097152), INT64_C(1048576),
  INT64_C(524288), INT64_C(262144), INT64_C(131072),
  INT64_C(65536), INT64_C(32768), INT64_C(16384),
  INT64_C(8192), INT64_C(4096), INT64_C(2048),
  INT64_C(1024), INT64_C(512), INT64_C(256),
  INT64_C(128), INT64_C(64), INT64_C(32),
  INT64_C(16), INT64_C(8), INT64_C(4),
  INT64_C(2), INT64_C(1)};
#define FX_HALF_PI_Q61 INT64_C(3622009729038561421)

/* v = m 2^e with 2^57 <= |m| < 2^58 (m = 0 for v = 0): the operands of the CORDIC, so that
 * its gain (1.65) and the half-plane rotation keep every iterate below 2^60. */
static void normalise(int64_t v, int *e, int64_t *m) {
  uint64_t a = v < 0 ? (uint64_t)0 - (uint64_t)v : (uint64_t)v;
  int s = 0;
  if (a == 0) {
    *m = 0;
    return;
  }
  while (a >= ((uint64_t)1 << 58)) {
    a >>= 1; /* exact enough: the bits dropped are below 2^-57 of the magnitude */
    ++s;
  }
  while (a < ((uint64_t)1 << 57)) {
    a <<= 1;
    --s;
  }
  *e += s;
  *m = v < 0 ? -(int64_t)a : (int64_t)a;
}

/* The angle of (x, y) in [-pi, pi], in Q61 (rad 2^61), for x = mx 2^ex, y = my 2^ey not both
 * zero: both brought to one exponent (the smaller operand shifted right, losing bits below
 * 2^-57 of the larger), the right half-plane by a quarter turn, then 62 vectoring steps. The
 * error is below 2^-52 rad. */
static int64_t angle_q61(int64_t x, int ex, int64_t y, int ey) {
  int64_t mx = 0, my = 0, z = 0;
  normalise(x, &ex, &mx);
  normalise(y, &ey, &my);
  if (mx == 0)
    ex = ey;
  if (my == 0)
    ey = ex;
  if (ex > ey)
    my = ex - ey > 62 ? (my < 0 ? -1 : 0) : fx_floor_shr64(my, ex - ey);
  else if (ey > ex)
    mx = ey - ex > 62 ? (mx < 0 ? -1 : 0) : fx_floor_shr64(mx, ey - ex);
  if (mx < 0) { /* a quarter turn toward the right half-plane */
    const int64_t t = mx;
    if (my >= 0) {
      mx = my;
      my = -t;
      z = FX_HALF_PI_Q61;
    } else {
      mx = -my;
      my = t;
      z = -FX_HALF_PI_Q61;
    }
  }
  {
    int i;
    for (i = 0; i < 62; ++i) {
      const int64_t dx = fx_floor_shr64(my, i), dy = fx_floor_shr64(mx, i);
      if (my > 0) {
        mx += dx;
        my -= dy;
        z += cordic_atan[i];
      } else if (my < 0) {
        mx -= dx;
        my += dy;
        z -= cordic_atan[i];
      }
    }
  }
  return z;
}

/* The angle in Q61 at price 2^er, rounded under FX_ROUNDING. */
static int32_t angle_at(int64_t z, int er) { return fx_narrow(fx_scale64(z, 61 + er)); }

int32_t fx_atan2(int32_t y, int ey, int32_t x, int ex, int er) {
  if (x == 0 && y == 0) { /* the analysis refuses a box containing (0, 0); C gives 0 */
    overflow();
    return 0;
  }
  return angle_at(angle_q61(x, ex, y, ey), er);
}

/* x 2^ex in Q62, clamped to [-1, 1] (a rounded argument can lie an LSB outside). */
static int64_t unit_q62(int32_t x, int ex) {
  const int s = ex + 62;
  const int64_t one = (int64_t)1 << 62;
  int64_t v;
  if (s >= 0) {
    const int64_t lim = s > 62 ? 0 : one >> s; /* |x| above lim is above 1 */
    if (x > lim)
      return one;
    if (x < -lim)
      return -one;
    v = (int64_t)x * ((int64_t)1 << s);
  } else {
    v = -s > 62 ? (x < 0 ? -1 : 0) : fx_floor_shr64(x, -s);
  }
  if (v > ((int64_t)1 << 62))
    v = (int64_t)1 << 62;
  if (v < -((int64_t)1 << 62))
    v = -((int64_t)1 << 62);
  return v;
}
/* sqrt(1 - u^2) for u in Q62, in Q62: sqrt(1 - u) sqrt(1 + u), each an integer square root of
 * a Q62 value (a Q31 root); the product is within 2^-29 of the exact one. */
static int64_t cosine_q62(int64_t u) {
  const uint64_t one = (uint64_t)1 << 62;
  const uint64_t a = isqrt64(one - (uint64_t)u), b = isqrt64(one + (uint64_t)u);
  return (int64_t)(a * b);
}

int32_t fx_asin(int32_t x, int ex, int er) {
  const int64_t u = unit_q62(x, ex), c = cosine_q62(u);
  if (u == 0)
    return 0;
  return angle_at(angle_q61(c, -62, u, -62), er);
}

int32_t fx_acos(int32_t x, int ex, int er) {
  const int64_t u = unit_q62(x, ex), c = cosine_q62(u);
  if (c == 0) /* x = +-1 */
    return u > 0 ? 0 : angle_at(2 * FX_HALF_PI_Q61, er);
  return angle_at(angle_q61(u, -62, c, -62), er);
}

/* ---- exp and log: 64-bit integer arithmetic ---- */
#define FX_LN2_Q56 INT64_C(49946518145322874) /* ln 2 2^56, to nearest */
#define FX_LN2_Q55 INT64_C(24973259072661437) /* ln 2 2^55, to nearest */

/* floor(a b / 2^62) for 0 <= a, b < 2^63, from 32-bit limbs (C99 has no 128-bit type). */
static uint64_t mulhi62(uint64_t a, uint64_t b) {
  const uint64_t a0 = a & 0xffffffffu, a1 = a >> 32, b0 = b & 0xffffffffu, b1 = b >> 32;
  const uint64_t p00 = a0 * b0, p01 = a0 * b1, p10 = a1 * b0, p11 = a1 * b1;
  const uint64_t mid = (p00 >> 32) + (p01 & 0xffffffffu) + (p10 & 0xffffffffu);
  const uint64_t hi = p11 + (p01 >> 32) + (p10 >> 32) + (mid >> 32); /* bits 64.. */
  const uint64_t lo = (mid << 32) | (p00 & 0xffffffffu);             /* bits 0..63 */
  return (hi << 2) | (lo >> 62);
}

/* floor(a 2^62 / d) for 0 <= a < d < 2^63: restoring division, one bit at a time. */
static uint64_t frac_div62(uint64_t a, uint64_t d) {
  uint64_t q = 0;
  int i;
  for (i = 0; i < 62; ++i) {
    a <<= 1; /* a < d < 2^63, so 2a < 2^64: no bit lost */
    q <<= 1;
    if (a >= d) {
      a -= d;
      q |= 1;
    }
  }
  return q;
}

/* exp(x 2^ex) at price 2^er. X = k ln2 + r with r in [0, ln 2) (X at 2^-56); exp(r) by its
 * Taylor series to r^17 / 17! in Q62 (Horner, each step rounded down); the result
 * exp(r) 2^k brought to 2^er with the one rounding of FX_ROUNDING. Within 2^-46 of the
 * exact value relative, before that rounding. |X| >= 128: an overflow above (saturated),
 * 0 below (exp(-128) is below 2^-184). */
int32_t fx_exp(int32_t x, int ex, int er) {
  const int s = ex + 56;
  int64_t X, k, r;
  uint64_t acc;
  int i;
  if (s >= 0) {
    /* |X| = |x| 2^s must stay below 2^63 (128 at 2^-56) */
    const int64_t lim = s >= 63 ? 1 : s <= 31 ? INT64_MAX : ((int64_t)1 << (63 - s));
    if (x > 0 && (int64_t)x >= lim) {
      overflow();
      return INT32_MAX;
    }
    if (x < 0 && -(int64_t)x >= lim)
      return 0;
    X = s >= 63 ? 0 : (int64_t)x * ((int64_t)1 << s);
  } else {
    X = -s > 62 ? (x < 0 ? -1 : 0) : fx_floor_shr64(x, -s);
  }
  k = X / FX_LN2_Q56;
  r = X - k * FX_LN2_Q56;
  if (r < 0) {
    r += FX_LN2_Q56;
    k -= 1;
  }
  {
    const uint64_t r62 = (uint64_t)r << 6, one = (uint64_t)1 << 62;
    acc = one;
    for (i = 17; i >= 1; --i)
      acc = one + mulhi62(acc, r62) / (uint64_t)i;
  }
  /* exp(X) = acc 2^-62 2^k, at 2^er: acc 2^(k - 62 - er) */
  {
    const int sh = 62 + er - (int)k;
    if (sh < -62 + 2) {
      overflow();
      return INT32_MAX;
    }
    return fx_narrow(fx_scale64((int64_t)acc, sh));
  }
}

/* log(x 2^ex) at price 2^er, x > 0: x = M 2^n with M in [1, 2) (M at 2^-62), then
 * log M = 2 atanh(z), z = (M - 1) / (M + 1) in [0, 1/3), by its series to z^41 / 41 in Q62;
 * n ln2 + log M at 2^-55, brought to 2^er with the one rounding of FX_ROUNDING. Within 2^-50
 * of the exact value before that rounding. x <= 0: an overflow, the most negative word. */
int32_t fx_log(int32_t x, int ex, int er) {
  uint64_t m = (uint64_t)(x > 0 ? x : 0);
  int n = ex;
  if (x <= 0) {
    overflow();
    return INT32_MIN;
  }
  while (m < ((uint64_t)1 << 62)) {
    m <<= 1;
    --n;
  }
  n += 62; /* x 2^ex = (m / 2^62) 2^n */
  {
    /* M at 2^-61 (its last bit dropped, 2^-62 relative): (M - 1) / (M + 1) with both below 2^63 */
    const uint64_t m61 = m >> 1, one61 = (uint64_t)1 << 61;
    const uint64_t z = frac_div62(m61 - one61, m61 + one61);
    const uint64_t z2 = mulhi62(z, z);
    uint64_t term = z, sum = z;
    int64_t l55;
    int j;
    for (j = 3; j <= 41; j += 2) {
      term = mulhi62(term, z2);
      sum += term / (uint64_t)j;
    }
    /* log M = 2 sum 2^-62 = sum 2^-61, at 2^-55: sum / 2^6 */
    l55 = (int64_t)n * FX_LN2_Q55 + (int64_t)(sum >> 6);
    return fx_narrow(fx_scale64(l55, 55 + er));
  }
}

/* ---- double words (fx_runtime.h) ---- */

/* The signed result of a magnitude q (qhi: any bits above 64) whose dropped part was at least
 * half (half) or nonzero (dropped): rounded as the target rounds, on the magnitude (to nearest,
 * up at half: ties away from zero; truncating, the floor of the signed value: up when
 * negative and anything dropped), then saturated to +-FX_WIDE_MAX. */
static int64_t wide_finish(int neg, uint64_t q, uint64_t qhi, int half, int dropped) {
#if FX_ROUNDING == FX_ROUND_NEAREST
  const int up = half;
  (void)dropped;
#else
  const int up = neg && dropped;
  (void)half;
#endif
  if (qhi != 0 || q > (uint64_t)FX_WIDE_MAX - (uint64_t)up) {
    overflow();
    return neg ? -FX_WIDE_MAX : FX_WIDE_MAX;
  }
  q += (uint64_t)up;
  return neg ? -(int64_t)q : (int64_t)q;
}

/* +-m 2^-s rounded once (s > 0) or +-m 2^|s|, m = hi 2^64 + lo an unsigned magnitude, then
 * saturated to +-FX_WIDE_MAX (wide_finish). */
static int64_t wide_round(int neg, uint64_t hi, uint64_t lo, int s) {
  uint64_t q;
  if (hi == 0 && lo == 0)
    return 0;
  if (s <= 0) {
    const int k = -s;
    if (hi != 0 || k >= 63 || lo > ((uint64_t)FX_WIDE_MAX >> k)) {
      overflow();
      return neg ? -FX_WIDE_MAX : FX_WIDE_MAX;
    }
    q = lo << k;
  } else {
    int up, dropped;
    uint64_t qhi;
    if (s >= 128) {
      q = qhi = 0;
      up = s == 128 && (hi >> 63) != 0; /* the half bit (nearest) */
      dropped = 1;
    } else {
      const int h = s - 1; /* the half bit's position */
      const uint64_t half = h >= 64 ? (hi >> (h - 64)) & 1 : (lo >> h) & 1;
      /* bits below the half bit */
      const int below = h >= 64 ? lo != 0 || (h > 64 && (hi & (((uint64_t)1 << (h - 64)) - 1)) != 0)
                                : h > 0 && (lo & (((uint64_t)1 << h) - 1)) != 0;
      if (s >= 64) {
        q = s == 64 ? hi : hi >> (s - 64);
        qhi = 0;
      } else {
        q = (lo >> s) | (hi << (64 - s));
        qhi = hi >> s;
      }
      up = (int)half;
      dropped = half != 0 || below;
    }
    return wide_finish(neg, q, qhi, up, dropped);
  }
  return neg ? -(int64_t)q : (int64_t)q;
}

static uint64_t magnitude(int64_t v) { return v < 0 ? (uint64_t)0 - (uint64_t)v : (uint64_t)v; }

int64_t fx_wmul(int64_t a, int64_t b, int s) {
  const uint64_t x = magnitude(a), y = magnitude(b);
  const uint64_t x0 = x & 0xffffffffu, x1 = x >> 32, y0 = y & 0xffffffffu, y1 = y >> 32;
  const uint64_t p00 = x0 * y0, p01 = x0 * y1, p10 = x1 * y0, p11 = x1 * y1;
  const uint64_t mid = (p00 >> 32) + (p01 & 0xffffffffu) + (p10 & 0xffffffffu);
  const uint64_t lo = (mid << 32) | (p00 & 0xffffffffu);
  const uint64_t hi = p11 + (p01 >> 32) + (p10 >> 32) + (mid >> 32);
  return wide_round((a < 0) != (b < 0), hi, lo, s);
}

int64_t fx_wdiv(int64_t a, int64_t b, int s) {
  const int neg = (a < 0) != (b < 0);
  const uint64_t x = magnitude(a), y = magnitude(b);
  uint64_t q = 0, r = 0;
  int up, dropped;
  if (y == 0) {
    overflow();
    return a >= 0 ? FX_WIDE_MAX : -FX_WIDE_MAX;
  }
  if (x == 0)
    return 0;
  if (s >= 0) {
    /* x 2^s / y by long division: x's 64 bits from the top, then s zero bits; r < y <= 2^63,
     * so 2r + 1 fits. Once q passes FX_WIDE_MAX every further bit only doubles it. */
    const long steps = 64L + s;
    long i;
    for (i = 0; i < steps; ++i) {
      const uint64_t bit = i < 64 ? (x >> (63 - i)) & 1 : 0;
      if (q > (uint64_t)FX_WIDE_MAX) {
        overflow();
        return neg ? -FX_WIDE_MAX : FX_WIDE_MAX;
      }
      q <<= 1;
      if (r >= y - r - bit) { /* 2r + bit >= y, without overflow */
        r = r - (y - r - bit);
        q |= 1;
      } else {
        r = 2 * r + bit;
      }
    }
    up = r >= y - r; /* 2r >= y: at or past half (nearest) */
    dropped = r != 0;
  } else {
    /* x / (y 2^k): q = floor(floor(x / 2^k) / y); with r1 its remainder and t the bit of x
     * just below 2^k, the quotient's fraction is at least half iff 2 r1 + t >= y */
    const int k = -s;
    const uint64_t xh = k >= 64 ? 0 : x >> k;
    const uint64_t t = k > 64 ? 0 : (x >> (k - 1)) & 1;
    const int xl = k >= 64 ? x != 0 : (x & (((uint64_t)1 << k) - 1)) != 0;
    q = xh / y;
    r = xh % y;
    up = r >= y - r - t; /* 2 r + t >= y */
    dropped = r != 0 || xl;
  }
  return wide_finish(neg, q, 0, up, dropped);
}

/* a 2^ea + b 2^eb at 2^e (fx_runtime.h): two's complement 128-bit values as (hi, lo) pairs.
 * Operands more than 63 bits apart: the finer one (below half the coarser one's LSB) is brought
 * to a working exponent w at most e - 1 by a floor shift that remembers whether it dropped a
 * bit (sticky), and the sum is rounded from 2 S + sticky at 2^(w-1) ("round to odd"): the
 * exact sum lies strictly between 2 S and 2 S + 2 there, as does 2 S + 1, and no rounding
 * point at 2^e (two or more bits coarser: even multiples) lies between them, so both round
 * alike. */
/* (hi, lo) = -(hi, lo) in 128-bit two's complement */
static void neg128(uint64_t *hi, uint64_t *lo) {
  *lo = ~*lo + 1;
  *hi = ~*hi + (*lo == 0);
}
/* sa a 2^ea + sb b 2^eb at 2^e, sa and sb signs (+1 or -1) */
static int64_t wide_add_at(int64_t a, int ea, int na, int64_t b, int eb, int nb, int e) {
  uint64_t ahi, alo, bhi, blo, hi, lo;
  int neg, w, k, sticky = 0;
  if (ea < eb) /* the coarser operand first */
    return wide_add_at(b, eb, nb, a, ea, na, e);
  /* at most 63 bits apart: exact at 2^eb (|a| 2^63 + |b| < 2^127) */
  w = eb;
  k = ea - eb;
  if (k > 63) {
    /* |b 2^eb| < 2^(ea - 1): b is below half of a's LSB. Worked at 2^w, w <= e - 1, with b's
     * bits below 2^w as a sticky bit, and a shifted at most 62 bits */
    w = ea - 62;
    if (w > e - 1)
      w = e - 1;
    k = ea - w;
    if (a == 0) { /* b alone: exact */
      w = eb;
      k = 0;
    } else if (k > 63 || (k == 63 && magnitude(a) > 1)) {
      /* |a 2^ea + b 2^eb| > |a| 2^(ea - 1) >= 2^62 LSB of 2^e: past the double word */
      overflow();
      return (a > 0) != na ? FX_WIDE_MAX : -FX_WIDE_MAX;
    }
  }
  if (w > eb) { /* b to 2^w: floor, remembering whether a bit dropped */
    const int kb = w - eb;
    if (kb <= 62) {
      sticky = ((uint64_t)b & (((uint64_t)1 << kb) - 1)) != 0;
      b = fx_floor_shr64(b, kb);
    } else {
      sticky = b != 0 && !(kb == 63 && b == INT64_MIN);
      b = b < 0 ? -1 : 0;
    }
  }
  /* -(b + f), 0 < f < 1, is (-b - 1) + (1 - f): its floor is -b - 1 (|b| <= 2^62 here) */
  if (nb && sticky)
    b = -b - 1;
  bhi = b < 0 ? ~(uint64_t)0 : 0;
  blo = (uint64_t)b;
  if (nb && !sticky)
    neg128(&bhi, &blo);
  ahi = a < 0 ? ~(uint64_t)0 : 0;
  alo = (uint64_t)a;
  if (k > 0 && a != 0) { /* a 2^k: a shift of the 128-bit value (at most 63 bits) */
    ahi = (ahi << k) | (alo >> (64 - k));
    alo <<= k;
  }
  if (na)
    neg128(&ahi, &alo);
  lo = alo + blo;
  hi = ahi + bhi + (lo < alo);
  if (sticky) { /* 2 S + 1 at 2^(w-1) */
    hi = (hi << 1) | (lo >> 63);
    lo = (lo << 1) | 1;
    w -= 1;
  }
  neg = (int)(hi >> 63);
  if (neg)
    neg128(&hi, &lo); /* the magnitude */
  return wide_round(neg, hi, lo, e - w);
}
int64_t fx_wadd_at(int64_t a, int ea, int64_t b, int eb, int e) { return wide_add_at(a, ea, 0, b, eb, 0, e); }
int64_t fx_wsub_at(int64_t a, int ea, int64_t b, int eb, int e) { return wide_add_at(a, ea, 0, b, eb, 1, e); }
