/* fx_runtime.h: the fixed-point runtime that code emitted by fxscale includes.
 *
 * Values are int32_t raw integers at a price (the value of one LSB): a physical value A is
 * stored as round(A / price). Products and quotients widen to int64_t. Every operation
 * here is defined behaviour in C99: no left shift of a negative value, no right shift of
 * a negative value (floor shifts are computed with division of non-negative values), no
 * conversion of an out-of-range value to a narrower type.
 *
 * Rounding (FX_ROUNDING, set by the emitted header from the target description):
 *   FX_ROUND_NEAREST  round to nearest, ties away from zero (symmetric: no bias on
 *                     zero-mean values, where ties toward +infinity would add a quarter LSB
 *                     per one-bit shift on average)
 *   FX_ROUND_TRUNCATE truncation as an arithmetic right shift does: floor(v / 2^s)
 * Checked mode (FX_CHECKED defined): a result that does not fit its word is counted in
 * fx_overflow_count and saturated, instead of being an error; without FX_CHECKED it is
 * saturated silently (never wrapped).
 *
 * Stated accuracy (tests/runtime checks each):
 *   fx_shr, fx_mul, fx_div, fx_rescale: exact rounding of the exact rational result;
 *   fx_sqrt: exact rounding of sqrt (the integer square root, then rounded);
 *   fx_sin, fx_cos: at most 3 LSB of the result for result prices of 2^-30 or coarser,
 *   3 * 2^-30 at finer prices (Horner evaluation at 2^-31 after an exact reduction to
 *   [-pi/4, pi/4]), for |angle| < 8 rad (larger angles count as an overflow; fxscale
 *   refuses an argument range that reaches 8 rad);
 *   fx_atan2: within 2^-52 rad of the exact angle before its one rounding to the result's
 *   price (so 1 LSB, truncating; half an LSB to nearest, plus 2^-52);
 *   fx_asin, fx_acos: within 2^-28 rad of the exact angle before that rounding (the
 *   cosine sqrt(1 - x^2) is formed from two 32-bit square roots);
 *   fx_exp: within 2^-46 of exp(x) relative before its one rounding; fx_log: within 2^-50
 *   absolute before its one rounding.
 * Shift amounts: every function taking a shift is defined for any int shift.
 */
#ifndef FX_RUNTIME_H
#define FX_RUNTIME_H

#include <stdint.h>

#define FX_ROUND_NEAREST 0
#define FX_ROUND_TRUNCATE 1
#ifndef FX_ROUNDING
#define FX_ROUNDING FX_ROUND_NEAREST
#endif

#ifdef __cplusplus
extern "C" {
#endif

/* The rounding fx_runtime.c was built with, as a symbol it defines: every emitted unit
 * refers to the one of its own rounding (fx_rounding_<unit>), so emitted code and a runtime
 * built for different roundings do not link ("undefined reference to
 * fx_runtime_rounds_by_truncation": build fx_runtime.c with -DFX_ROUNDING=FX_ROUND_TRUNCATE,
 * as the target's fx_types.h says). Linked together, the out-of-line functions (fx_sqrt,
 * fx_div_long, ...) would round otherwise than the inline ones. */
#if FX_ROUNDING == FX_ROUND_NEAREST
#define FX_RUNTIME_ROUNDING fx_runtime_rounds_to_nearest
#elif FX_ROUNDING == FX_ROUND_TRUNCATE
#define FX_RUNTIME_ROUNDING fx_runtime_rounds_by_truncation
#else
#error "FX_ROUNDING must be FX_ROUND_NEAREST (0) or FX_ROUND_TRUNCATE (1)"
#endif
extern const int FX_RUNTIME_ROUNDING;

/* Overflows counted in checked mode (defined in fx_runtime.c). */
extern long fx_overflow_count;
/* Checked mode also says where: each runtime call of the emitted code first records its
 * file and line (the macros at the end of this header), and the first overflow and the
 * first violated fx::range keep the site they happened at. The emitted line starts with
 * its source line as a comment ("/ * vs_split.cpp:73 * /"), so a site names the source. */
extern const char *fx_site_file;
extern int fx_site_line;
extern const char *fx_first_overflow_file, *fx_first_assume_file;
extern int fx_first_overflow_line, fx_first_assume_line;
static inline void fx_note_overflow(void) {
  if (fx_overflow_count++ == 0) {
    fx_first_overflow_file = fx_site_file;
    fx_first_overflow_line = fx_site_line;
  }
}

/* floor(v / 2^s), s >= 0, for any int64_t v. Written on |v| so that each bound of the
 * result is one exact expression of the same bound of v (an interval analyzer such as
 * Frama-C EVA then loses nothing here); the last line covers |v| near 2^63, where -v + d - 1
 * would overflow: C99 division truncates toward zero, so a negative v with a remainder is
 * one below its truncated quotient. */
static inline int64_t fx_floor_shr64(int64_t v, int s) {
  if (s > 62) /* |v| < 2^63 <= 2^s */
    return v < 0 ? -1 : 0;
  const int64_t d = (int64_t)1 << s;
  if (v >= 0)
    return v / d;
  if (v >= -INT64_MAX + (d - 1))
    return -((-v + (d - 1)) / d);
  {
    const int64_t q = v / d;
    return q * d != v ? q - 1 : q;
  }
}

/* Saturate a wide value to int32_t (counting in checked mode). Under FX_PROVE_NO_OVERFLOW
 * (the Frama-C EVA build) it is a plain conversion, so that a value that may not fit its
 * word is an alarm (-warn-signed-downcast) instead of a silent saturation. */
static inline int32_t fx_narrow(int64_t v) {
#ifdef FX_PROVE_NO_OVERFLOW
  return (int32_t)v;
#endif
  if (v > INT32_MAX) {
#ifdef FX_CHECKED
    fx_note_overflow();
#endif
    return INT32_MAX;
  }
  if (v < INT32_MIN) {
#ifdef FX_CHECKED
    fx_note_overflow();
#endif
    return INT32_MIN;
  }
  return (int32_t)v;
}

/* v * 2^-s rounded (s > 0), or v * 2^|s| (s <= 0), as a wide value. Defined for every
 * shift: beyond 62 bits to the right every |v| < 2^63 rounds to 0 (or, truncating, a
 * negative v to -1); beyond 62 bits to the left any v != 0 overflows. */
static inline int64_t fx_scale64(int64_t v, int s) {
  if (s > 62) {
#if FX_ROUNDING == FX_ROUND_NEAREST
    /* |v| / 2^63 < 1/2 only for |v| < 2^62, and at s = 63 |v| >= 2^62 rounds to +-1 */
    if (s == 63 && (v >= ((int64_t)1 << 62) || v <= -((int64_t)1 << 62)))
      return v > 0 ? 1 : -1;
    return 0;
#else
    return v < 0 ? -1 : 0;
#endif
  }
  if (s < -62) {
    if (v == 0)
      return 0;
#ifdef FX_CHECKED
    fx_note_overflow();
#endif
    return v > 0 ? INT64_MAX / 2 : -(INT64_MAX / 2);
  }
  if (s <= 0) {
    /* multiply instead of shifting a possibly negative value */
    const int64_t m = (int64_t)1 << (-s);
    if (v > INT64_MAX / m || v < -(INT64_MAX / m)) {
#ifdef FX_CHECKED
      fx_note_overflow();
#endif
      return v > 0 ? INT64_MAX / 2 : -(INT64_MAX / 2);
    }
    return v * m;
  }
#if FX_ROUNDING == FX_ROUND_NEAREST
  {
    /* Ties away from zero: (|v| + d/2) / d with the sign of v, exact per bound for an interval
     * analyzer; the remainder form below only for |v| within d/2 of 2^63. */
    const int64_t d = (int64_t)1 << s, h = d / 2;
    if (v >= 0 && v <= INT64_MAX - h)
      return (v + h) / d;
    if (v < 0 && v >= -INT64_MAX + h)
      return -((-v + h) / d);
    {
      const int64_t q = fx_floor_shr64(v, s), r = v - q * d; /* 0 <= r < d */
      return (r > d - r || (r == d - r && q >= 0)) ? q + 1 : q;
    }
  }
#else
  return fx_floor_shr64(v, s);
#endif
}

/* Bring a raw value from price 2^e_from to price 2^e_to. */
static inline int32_t fx_rescale(int32_t v, int e_from, int e_to) {
  return fx_narrow(fx_scale64(v, e_to - e_from));
}

/* Multiply by the constant m * 2^-s (a non-power-of-two price ratio), rounded once. */
static inline int32_t fx_rescale_const(int32_t v, int32_t m, int s) {
  return fx_narrow(fx_scale64((int64_t)v * m, s));
}

/* a * b: the exact 64-bit product at price pa * pb, shifted by s to the result's price. */
static inline int32_t fx_mul(int32_t a, int32_t b, int s) {
  return fx_narrow(fx_scale64((int64_t)a * b, s));
}

/* Rounded quotient n / d of 64-bit values (d != 0) under FX_ROUNDING. */
static inline int64_t fx_div64(int64_t n, int64_t d) {
  if (d < 0) {
    n = -n;
    d = -d;
  }
  if (d == 0) { /* callers never divide by zero; this keeps the function total */
#ifdef FX_CHECKED
    fx_note_overflow();
#endif
    return n >= 0 ? INT32_MAX : INT32_MIN;
  }
  int64_t q = n / d, r = n % d; /* C99: q truncated toward zero, r has n's sign */
  if (r < 0) {
    q -= 1;
    r += d;
  }
#if FX_ROUNDING == FX_ROUND_NEAREST
  if (r > d - r || (r == d - r && q >= 0)) /* ties away from zero */
    q += 1;
#endif
  return q;
}

/* a / b at the result's price: the dividend pre-shifted by s (s >= 0: a * 2^s / b;
 * s < 0: a / (b * 2^-s)), rounded once. b == 0 counts as an overflow and saturates.
 * Pre-shifts beyond 31 bits (a * 2^s no longer fits 64 bits) use long division. */
int32_t fx_div_long(int32_t a, int32_t b, int s);
static inline int32_t fx_div(int32_t a, int32_t b, int s) {
  if (b == 0) {
#ifdef FX_CHECKED
    fx_note_overflow();
#endif
    return a >= 0 ? INT32_MAX : INT32_MIN;
  }
  if (s > 31)
    return fx_div_long(a, b, s);
  if (s >= 0)
    return fx_narrow(fx_div64((int64_t)a * ((int64_t)1 << s), b));
  if (-s > 31) {
    /* |a 2^s / b| <= |a| 2^-32 <= 1/2, equal only for a = INT32_MIN, |b| = 1, s = -32:
     * rounds to 0 (that tie away from zero), or (truncating) a negative quotient to -1 */
#if FX_ROUNDING == FX_ROUND_NEAREST
    if (s == -32 && a == INT32_MIN && (b == 1 || b == -1))
      return b == 1 ? -1 : 1;
    return 0;
#else
    return a != 0 && ((a < 0) != (b < 0)) ? -1 : 0;
#endif
  }
  return fx_narrow(fx_div64(a, (int64_t)b * ((int64_t)1 << (-s))));
}

/* Helpers for values already at one price. */
static inline int32_t fx_abs(int32_t a) { return a < 0 ? fx_narrow(-(int64_t)a) : a; }
static inline int32_t fx_min(int32_t a, int32_t b) { return a < b ? a : b; }
static inline int32_t fx_max(int32_t a, int32_t b) { return a > b ? a : b; }
static inline int32_t fx_add(int32_t a, int32_t b) { return fx_narrow((int64_t)a + b); }
static inline int32_t fx_sub(int32_t a, int32_t b) { return fx_narrow((int64_t)a - b); }
/* a ± b at 2^e, a at 2^ea and b at 2^eb, both brought to 2^e in 64 bits: the form for an
 * operand larger than the result's word can hold (a cancelling difference), whose left
 * shift to the result's price would not fit 32 bits. Each operand is rounded once, as by
 * fx_rescale; the sum is narrowed once. */
/* Where 2^e is at least as fine as both operands and more than 31 bits finer than the
 * coarser one (x - x priced for its exact range [0, 0]), the operands are added exactly at
 * the finer operand's price and the sum is brought to 2^e: shifting the operands themselves
 * 2^e would leave 64 bits although the sum fits. Both forms are exact there. */
static inline int fx_align_at(int ea, int eb, int e) {
  const int lo = ea < eb ? ea : eb, hi = ea < eb ? eb : ea;
  return (e <= lo && hi - e > 31) ? lo : e;
}
/* x + y for wide values, saturated (and counted) where it would leave 64 bits. */
static inline int64_t fx_add64(int64_t x, int64_t y) {
  if ((y > 0 && x > INT64_MAX - y) || (y < 0 && x < INT64_MIN - y)) {
#ifdef FX_CHECKED
    fx_note_overflow();
#endif
    return y > 0 ? INT64_MAX / 2 : -(INT64_MAX / 2);
  }
  return x + y;
}
static inline int32_t fx_add_at(int32_t a, int ea, int32_t b, int eb, int e) {
  const int w = fx_align_at(ea, eb, e);
  return fx_narrow(fx_scale64(fx_add64(fx_scale64(a, w - ea), fx_scale64(b, w - eb)), e - w));
}
static inline int32_t fx_sub_at(int32_t a, int ea, int32_t b, int eb, int e) {
  const int w = fx_align_at(ea, eb, e);
  /* -b: fx_scale64 keeps |v| <= INT64_MAX, so its negation is defined */
  return fx_narrow(fx_scale64(fx_add64(fx_scale64(a, w - ea), -fx_scale64(b, w - eb)), e - w));
}
static inline int32_t fx_neg(int32_t a) { return fx_narrow(-(int64_t)a); }
/* The integer part (toward zero, as C's conversion) of a * 2^e. */
static inline int32_t fx_trunc_int(int32_t a, int e) {
  if (e >= 0)
    return fx_narrow(fx_scale64(a, -e));
  if (e < -31)
    return 0;
  return a >= 0 ? (int32_t)(a / ((int64_t)1 << -e)) : (int32_t)(-((-(int64_t)a) / ((int64_t)1 << -e)));
}
/* An fx::range assumption: counted in checked mode when violated; the value passes. In the
 * EVA build (FX_PROVE_NO_OVERFLOW) the value is clamped to the assumed range, which is the
 * identity whenever the assumption holds: EVA then proves the code under the assumptions
 * the analysis stated (and reported). */
extern long fx_assume_count;
static inline void fx_note_assume(void) {
  if (fx_assume_count++ == 0) {
    fx_first_assume_file = fx_site_file;
    fx_first_assume_line = fx_site_line;
  }
}
/* A host's value on its way into the emitted code (fx_types.h's NAME_to_raw): in checked mode
 * one outside the range the analysis covers, for which the price was chosen, is counted as a
 * violated assumption, at the helper's line of fx_types.h. */
#ifdef FX_CHECKED
#define FX_HOST_IN(v, lo, hi)                                                                     \
  ((v) >= (lo) && (v) <= (hi) ? (void)0 : (fx_site_file = "fx_types.h", fx_site_line = __LINE__, fx_note_assume()))
#else
#define FX_HOST_IN(v, lo, hi) ((void)(v))
#endif
static inline int64_t fx_assume64(int64_t a, int64_t lo, int64_t hi) {
#ifdef FX_CHECKED
  if (a < lo || a > hi)
    fx_note_assume();
#endif
#ifdef FX_PROVE_NO_OVERFLOW
  return a < lo ? lo : a > hi ? hi : a;
#else
  (void)lo;
  (void)hi;
  return a;
#endif
}
static inline int32_t fx_assume(int32_t a, int32_t lo, int32_t hi) {
  return (int32_t)fx_assume64(a, lo, hi); /* in [INT32_MIN, INT32_MAX]: a, lo and hi are */
}

/* The sign of a 2^ea - b 2^eb (-1, 0, 1), exactly, for any two exponents: the coarser
 * operand is scaled up in 64 bits while that fits (a shift up to 32 bits), and beyond that
 * its magnitude alone decides (|a| 2^33 exceeds any int32_t). */
static inline int fx_cmp_at(int32_t a, int ea, int32_t b, int eb) {
  if (ea < eb)
    return -fx_cmp_at(b, eb, a, ea);
  if (ea - eb > 32) {
    if (a != 0)
      return a > 0 ? 1 : -1;
    return (b < 0) - (b > 0);
  }
  {
    const int64_t A = (int64_t)a * ((int64_t)1 << (ea - eb)); /* |A| <= 2^63, INT64_MIN at worst */
    return (A > b) - (A < b);
  }
}

/* min and max of a at 2^ea and b at 2^eb, compared exactly (in 64 bits, at the finer
 * price), the winner brought to the result's price 2^e (which holds it: it is in the
 * result's range; the loser need not fit there). */
static inline int32_t fx_min_at(int32_t a, int ea, int32_t b, int eb, int e) {
  /* a <= b exactly, written so that a sound analyzer can bound a by b: for integers,
   * a 2^k <= b  <=>  a <= floor(b / 2^k) */
  if (ea > eb) {
    if ((int64_t)a <= fx_floor_shr64(b, ea - eb))
      return fx_rescale(a, ea, e);
  } else if (eb - ea > 31) { /* b 2^(eb - ea) may not fit 64 bits */
    if (fx_cmp_at(a, ea, b, eb) <= 0)
      return fx_rescale(a, ea, e);
  } else if ((int64_t)a <= fx_scale64(b, ea - eb)) {
    return fx_rescale(a, ea, e);
  }
  return fx_rescale(b, eb, e);
}
static inline int32_t fx_max_at(int32_t a, int ea, int32_t b, int eb, int e) {
  /* a 2^k >= b  <=>  a >= ceil(b / 2^k) = -floor(-b / 2^k) */
  if (ea > eb) {
    if ((int64_t)a >= -fx_floor_shr64(-(int64_t)b, ea - eb))
      return fx_rescale(a, ea, e);
  } else if (eb - ea > 31) { /* b 2^(eb - ea) may not fit 64 bits */
    if (fx_cmp_at(a, ea, b, eb) >= 0)
      return fx_rescale(a, ea, e);
  } else if ((int64_t)a >= fx_scale64(b, ea - eb)) {
    return fx_rescale(a, ea, e);
  }
  return fx_rescale(b, eb, e);
}

/* a * a, formed from |a| so that the square is visibly non-negative to a sound analyzer. */
static inline int32_t fx_sqr(int32_t a, int s) {
  const int64_t m = a < 0 ? -(int64_t)a : (int64_t)a;
  return fx_narrow(fx_scale64(m * m, s));
}

/* The product and quotient before they are narrowed to the word, and an assumption on a
 * wide value: fxscale emits fx_narrow(fx_assume64(fx_div_wide(...))) for fx::range(a / b, ...),
 * so that the assumed range bounds the quotient before the conversion (for the EVA build). */
static inline int64_t fx_div_wide(int32_t a, int32_t b, int s) {
  if (b == 0 || s > 31 || s < -31)
    return fx_div(a, b, s);
  if (s >= 0)
    return fx_div64((int64_t)a * ((int64_t)1 << s), b);
  return fx_div64(a, (int64_t)b * ((int64_t)1 << (-s)));
}
static inline int64_t fx_mul_wide(int32_t a, int32_t b, int s) { return fx_scale64((int64_t)a * b, s); }

/* Double words (FX_WIDE): a value whose dynamic range one 32-bit word cannot usefully hold
 * is an int64_t raw word at a power-of-two price, of at most FX_WIDE_MAX = 2^62 - 1 in
 * magnitude (one bit below int64_t, so that the sum of two double words is defined C). Every
 * operation on them rounds once, as its 32-bit counterpart, and saturates to +-FX_WIDE_MAX
 * (counted in checked mode); fx_wmul and fx_wdiv form the exact 128-bit product or
 * pre-shifted dividend from 32-bit halves (portable C99, no 128-bit type). */
#define FX_WIDE_MAX (INT64_MAX / 2)
static inline int64_t fx_wsat(int64_t v) {
#ifdef FX_PROVE_NO_OVERFLOW
  return v; /* the EVA build: a value past the double word is an alarm where it is computed */
#endif
  if (v > FX_WIDE_MAX || v < -FX_WIDE_MAX) {
#ifdef FX_CHECKED
    fx_note_overflow();
#endif
    return v > 0 ? FX_WIDE_MAX : -FX_WIDE_MAX;
  }
  return v;
}
/* v * 2^-s rounded (s > 0) or v * 2^|s| (s <= 0) in the double word: a 32-bit or double-word
 * raw value brought to another price. */
static inline int64_t fx_wscale(int64_t v, int s) { return fx_wsat(fx_scale64(v, s)); }
/* A double word narrowed to a 32-bit word: brought to its price by s, then saturated. */
static inline int32_t fx_wnarrow(int64_t v, int s) { return fx_narrow(fx_scale64(v, s)); }
static inline int64_t fx_wadd(int64_t a, int64_t b) { return fx_wsat(fx_add64(a, b)); }
/* (an operand past the double word is saturated first, so that its negation is defined) */
static inline int64_t fx_wsub(int64_t a, int64_t b) { return fx_wsat(fx_add64(a, -fx_wsat(b))); }
static inline int64_t fx_wneg(int64_t a) { return -fx_wsat(a); }
static inline int64_t fx_wabs(int64_t a) {
  const int64_t c = fx_wsat(a);
  return c < 0 ? -c : c;
}
/* a * b (each a double word or a 32-bit word) as the exact 128-bit product at pa * pb, shifted
 * by s to the result's price and rounded once. */
int64_t fx_wmul(int64_t a, int64_t b, int s);
/* round(a * 2^s / b) in the double word (s < 0: a / (b * 2^-s)), exactly, for any s; b == 0
 * counts as an overflow and saturates. */
int64_t fx_wdiv(int64_t a, int64_t b, int s);
/* a 2^ea + b 2^eb (and minus) at 2^e for double words at any two exponents, rounded once to
 * 2^e and saturated: the exact sum in 128 bits (where the operands are more than 62 bits
 * apart, the finer one's bits below that, remembered as a sticky bit). The form for a
 * cancelling difference, whose operands do not fit the double word at its price. */
int64_t fx_wadd_at(int64_t a, int ea, int64_t b, int eb, int e);
int64_t fx_wsub_at(int64_t a, int ea, int64_t b, int eb, int e);
/* The sign of a 2^ea - b 2^eb (-1, 0, 1) exactly, for double words and any exponents. The
 * coarser operand is taken as the first, its sign flipped back at the end (no recursion:
 * Frama-C EVA needs a specification for a recursive function). */
static inline int fx_wcmp_at(int64_t a, int ea, int64_t b, int eb) {
  int flip = 1;
  if (ea < eb) {
    const int64_t t = a;
    const int et = ea;
    a = b;
    ea = eb;
    b = t;
    eb = et;
    flip = -1;
  }
  if (a == 0)
    return flip * ((b < 0) - (b > 0));
  {
    const int d = ea - eb;
    const uint64_t m = a < 0 ? (uint64_t)0 - (uint64_t)a : (uint64_t)a;
    /* |a| 2^d beyond INT64_MAX is at least every |b|: a's sign decides, unless both are
     * exactly -2^63 */
    if (d >= 63 || m > ((uint64_t)INT64_MAX >> d)) {
      if (a < 0 && b == INT64_MIN && d < 64 && m == ((uint64_t)1 << 63) >> d)
        return 0;
      return flip * (a > 0 ? 1 : -1);
    }
    {
      const int64_t A = a * ((int64_t)1 << d);
      return flip * ((A > b) - (A < b));
    }
  }
}

/* min and max of double words a at 2^ea and b at 2^eb, compared exactly (fx_wcmp_at), the
 * winner brought to the result's price 2^e and saturated to the double word (it is in the
 * result's range; the loser need not fit there). */
static inline int64_t fx_wmin_at(int64_t a, int ea, int64_t b, int eb, int e) {
  return fx_wcmp_at(a, ea, b, eb) <= 0 ? fx_wscale(a, e - ea) : fx_wscale(b, e - eb);
}
static inline int64_t fx_wmax_at(int64_t a, int ea, int64_t b, int eb, int e) {
  return fx_wcmp_at(a, ea, b, eb) >= 0 ? fx_wscale(a, e - ea) : fx_wscale(b, e - eb);
}

/* sqrt(x * 2^ex) at price 2^er (x >= 0; a negative x counts as an overflow, result 0). */
int32_t fx_sqrt(int32_t x, int ex, int er);
/* sin and cos of the angle x * 2^ex (radians) at price 2^er. */
int32_t fx_sin(int32_t x, int ex, int er);
int32_t fx_cos(int32_t x, int ex, int er);
/* Both at once, from one reduction: *s = fx_sin(x, ex, es), *c = fx_cos(x, ex, ec), bit for
 * bit (an angle outside the reduction counts one overflow, not two). */
void fx_sincos(int32_t x, int ex, int es, int ec, int32_t *s, int32_t *c);
/* atan2(y 2^ey, x 2^ex) in [-pi, pi] at price 2^er ((0, 0) counts as an overflow, result 0);
 * asin, acos of x 2^ex (clamped to [-1, 1]) at price 2^er. */
int32_t fx_atan2(int32_t y, int ey, int32_t x, int ex, int er);
int32_t fx_asin(int32_t x, int ex, int er);
int32_t fx_acos(int32_t x, int ex, int er);
/* exp(x 2^ex) and log(x 2^ex) (x > 0; else an overflow, INT32_MIN) at price 2^er. */
int32_t fx_exp(int32_t x, int ex, int er);
int32_t fx_log(int32_t x, int ex, int er);

/* Operation counts of an instrumented run. Emitted code compiled with FX_COUNT_OPS
 * defined (fx_runtime.c itself is compiled without it) counts every call it makes of a
 * runtime function in fx_op_calls[FX_OPC_<name>], by function: the measured counterpart of
 * the counts `fxscale cost` derives from the same code without running it. Calls inside
 * the runtime are not counted (the macros below are defined after the functions). */
#define FX_RUNTIME_FUNCTIONS(X)                                                                   \
  X(fx_narrow) X(fx_scale64) X(fx_floor_shr64) X(fx_rescale) X(fx_rescale_const) X(fx_mul)         \
  X(fx_div64) X(fx_div_long) X(fx_div) X(fx_abs) X(fx_min) X(fx_max) X(fx_add) X(fx_sub)           \
  X(fx_align_at) X(fx_add64) X(fx_add_at) X(fx_sub_at) X(fx_neg) X(fx_trunc_int) X(fx_assume64)   \
  X(fx_assume) X(fx_cmp_at) X(fx_min_at) X(fx_max_at) X(fx_sqr) X(fx_div_wide) X(fx_mul_wide)      \
  X(fx_sqrt) X(fx_sin) X(fx_cos) X(fx_sincos) X(fx_atan2) X(fx_asin) X(fx_acos) X(fx_exp) \
  X(fx_log) X(fx_wsat) X(fx_wscale) X(fx_wnarrow) X(fx_wadd) X(fx_wsub) X(fx_wneg) X(fx_wabs)     \
  X(fx_wmul) X(fx_wdiv) X(fx_wcmp_at) X(fx_wadd_at) X(fx_wsub_at) X(fx_wmin_at) X(fx_wmax_at)
#define FX_OPC_ENUM(f) FX_OPC_##f,
enum { FX_RUNTIME_FUNCTIONS(FX_OPC_ENUM) FX_OPC_N };
#undef FX_OPC_ENUM
extern unsigned long long fx_op_calls[FX_OPC_N];
extern const int fx_op_calls_n; /* FX_OPC_N, for a program that loads the code */
extern const char *const fx_op_names[FX_OPC_N];
#if (defined(FX_COUNT_OPS) || defined(FX_CHECKED)) && !defined(FX_RUNTIME_IMPL)
/* A function, so that two counts in the arguments of one call are sequenced (C99 6.5.2.2):
 * counts the call (FX_COUNT_OPS) and records its site (FX_CHECKED). */
static inline void fx_count_op_at(int k, const char *file, int line) {
#if defined(FX_COUNT_OPS)
  ++fx_op_calls[k];
#endif
  fx_site_file = file;
  fx_site_line = line;
  (void)k;
}
#define fx_count_op(k) fx_count_op_at(k, __FILE__, __LINE__)
#define fx_narrow(...) (fx_count_op(FX_OPC_fx_narrow), fx_narrow(__VA_ARGS__))
#define fx_scale64(...) (fx_count_op(FX_OPC_fx_scale64), fx_scale64(__VA_ARGS__))
#define fx_floor_shr64(...) (fx_count_op(FX_OPC_fx_floor_shr64), fx_floor_shr64(__VA_ARGS__))
#define fx_rescale(...) (fx_count_op(FX_OPC_fx_rescale), fx_rescale(__VA_ARGS__))
#define fx_rescale_const(...) (fx_count_op(FX_OPC_fx_rescale_const), fx_rescale_const(__VA_ARGS__))
#define fx_mul(...) (fx_count_op(FX_OPC_fx_mul), fx_mul(__VA_ARGS__))
#define fx_div64(...) (fx_count_op(FX_OPC_fx_div64), fx_div64(__VA_ARGS__))
#define fx_div_long(...) (fx_count_op(FX_OPC_fx_div_long), fx_div_long(__VA_ARGS__))
#define fx_div(...) (fx_count_op(FX_OPC_fx_div), fx_div(__VA_ARGS__))
#define fx_abs(...) (fx_count_op(FX_OPC_fx_abs), fx_abs(__VA_ARGS__))
#define fx_min(...) (fx_count_op(FX_OPC_fx_min), fx_min(__VA_ARGS__))
#define fx_max(...) (fx_count_op(FX_OPC_fx_max), fx_max(__VA_ARGS__))
#define fx_add(...) (fx_count_op(FX_OPC_fx_add), fx_add(__VA_ARGS__))
#define fx_sub(...) (fx_count_op(FX_OPC_fx_sub), fx_sub(__VA_ARGS__))
#define fx_align_at(...) (fx_count_op(FX_OPC_fx_align_at), fx_align_at(__VA_ARGS__))
#define fx_add64(...) (fx_count_op(FX_OPC_fx_add64), fx_add64(__VA_ARGS__))
#define fx_add_at(...) (fx_count_op(FX_OPC_fx_add_at), fx_add_at(__VA_ARGS__))
#define fx_sub_at(...) (fx_count_op(FX_OPC_fx_sub_at), fx_sub_at(__VA_ARGS__))
#define fx_neg(...) (fx_count_op(FX_OPC_fx_neg), fx_neg(__VA_ARGS__))
#define fx_trunc_int(...) (fx_count_op(FX_OPC_fx_trunc_int), fx_trunc_int(__VA_ARGS__))
#define fx_assume64(...) (fx_count_op(FX_OPC_fx_assume64), fx_assume64(__VA_ARGS__))
#define fx_assume(...) (fx_count_op(FX_OPC_fx_assume), fx_assume(__VA_ARGS__))
#define fx_cmp_at(...) (fx_count_op(FX_OPC_fx_cmp_at), fx_cmp_at(__VA_ARGS__))
#define fx_min_at(...) (fx_count_op(FX_OPC_fx_min_at), fx_min_at(__VA_ARGS__))
#define fx_max_at(...) (fx_count_op(FX_OPC_fx_max_at), fx_max_at(__VA_ARGS__))
#define fx_sqr(...) (fx_count_op(FX_OPC_fx_sqr), fx_sqr(__VA_ARGS__))
#define fx_div_wide(...) (fx_count_op(FX_OPC_fx_div_wide), fx_div_wide(__VA_ARGS__))
#define fx_mul_wide(...) (fx_count_op(FX_OPC_fx_mul_wide), fx_mul_wide(__VA_ARGS__))
#define fx_sqrt(...) (fx_count_op(FX_OPC_fx_sqrt), fx_sqrt(__VA_ARGS__))
#define fx_sin(...) (fx_count_op(FX_OPC_fx_sin), fx_sin(__VA_ARGS__))
#define fx_cos(...) (fx_count_op(FX_OPC_fx_cos), fx_cos(__VA_ARGS__))
#define fx_sincos(...) (fx_count_op(FX_OPC_fx_sincos), fx_sincos(__VA_ARGS__))
#define fx_atan2(...) (fx_count_op(FX_OPC_fx_atan2), fx_atan2(__VA_ARGS__))
#define fx_asin(...) (fx_count_op(FX_OPC_fx_asin), fx_asin(__VA_ARGS__))
#define fx_acos(...) (fx_count_op(FX_OPC_fx_acos), fx_acos(__VA_ARGS__))
#define fx_exp(...) (fx_count_op(FX_OPC_fx_exp), fx_exp(__VA_ARGS__))
#define fx_log(...) (fx_count_op(FX_OPC_fx_log), fx_log(__VA_ARGS__))
#define fx_wsat(...) (fx_count_op(FX_OPC_fx_wsat), fx_wsat(__VA_ARGS__))
#define fx_wscale(...) (fx_count_op(FX_OPC_fx_wscale), fx_wscale(__VA_ARGS__))
#define fx_wnarrow(...) (fx_count_op(FX_OPC_fx_wnarrow), fx_wnarrow(__VA_ARGS__))
#define fx_wadd(...) (fx_count_op(FX_OPC_fx_wadd), fx_wadd(__VA_ARGS__))
#define fx_wsub(...) (fx_count_op(FX_OPC_fx_wsub), fx_wsub(__VA_ARGS__))
#define fx_wneg(...) (fx_count_op(FX_OPC_fx_wneg), fx_wneg(__VA_ARGS__))
#define fx_wabs(...) (fx_count_op(FX_OPC_fx_wabs), fx_wabs(__VA_ARGS__))
#define fx_wmul(...) (fx_count_op(FX_OPC_fx_wmul), fx_wmul(__VA_ARGS__))
#define fx_wdiv(...) (fx_count_op(FX_OPC_fx_wdiv), fx_wdiv(__VA_ARGS__))
#define fx_wcmp_at(...) (fx_count_op(FX_OPC_fx_wcmp_at), fx_wcmp_at(__VA_ARGS__))
#define fx_wadd_at(...) (fx_count_op(FX_OPC_fx_wadd_at), fx_wadd_at(__VA_ARGS__))
#define fx_wsub_at(...) (fx_count_op(FX_OPC_fx_wsub_at), fx_wsub_at(__VA_ARGS__))
#define fx_wmin_at(...) (fx_count_op(FX_OPC_fx_wmin_at), fx_wmin_at(__VA_ARGS__))
#define fx_wmax_at(...) (fx_count_op(FX_OPC_fx_wmax_at), fx_wmax_at(__VA_ARGS__))
#endif

#ifdef __cplusplus
}
#endif

#endif /* FX_RUNTIME_H */
