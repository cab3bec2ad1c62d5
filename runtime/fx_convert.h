/* fx_convert.h: for the integrator (host side, not the target): physical values to raw
 * integers at a price and back. Emitted headers give every field's price (fx_types.h). */
#ifndef FX_CONVERT_H
#define FX_CONVERT_H

#include <math.h>
#include <stdint.h>

/* A physical value to its raw word at `price`, rounded as the target rounds (truncate: floor;
 * else to nearest with ties away from zero), saturated to the word; and back. The emitted
 * headers' NAME_to_raw / NAME_from_raw call these with their target's rounding. */
static inline int32_t fx_to_raw(double v, double price, int truncate) {
  const double r = truncate ? floor(v / price) : round(v / price);
  return r >= 2147483647.0 ? INT32_MAX : r <= -2147483648.0 ? INT32_MIN : (int32_t)r;
}
static inline double fx_from_raw(int32_t raw, double price) { return raw * price; }
/* The same for a double word (FX_WIDE): saturated to +-(2^62 - 1), fx_runtime.h's FX_WIDE_MAX.
 * A double holds 53 bits: a raw word beyond 2^53 is the rounded physical value's nearest. */
static inline int64_t fx_to_raw64(double v, double price, int truncate) {
  const double r = truncate ? floor(v / price) : round(v / price);
  const double lim = 4611686018427387903.0; /* 2^62 - 1, rounded to the double 2^62 */
  return r >= lim ? INT64_MAX / 2 : r <= -lim ? -(INT64_MAX / 2) : (int64_t)r;
}
static inline double fx_from_raw64(int64_t raw, double price) { return (double)raw * price; }

/* The host's own conversion, to nearest with ties to even (the default floating-point rounding
 * mode, not the target's): for a host program's physical values; use NAME_to_raw (fx_to_raw,
 * the target's rounding) where the emitted code's own rounding matters. They differ only on
 * values exactly half-way between two raw words. */
static inline int32_t fx_from_double(double v, double price) {
  const double r = nearbyint(v / price);
  return r >= 2147483647.0 ? INT32_MAX : r <= -2147483648.0 ? INT32_MIN : (int32_t)r;
}
static inline double fx_to_double(int32_t raw, double price) { return raw * price; }

#endif
