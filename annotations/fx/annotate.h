/* fx/annotate.h: the range, price and kernel annotations fxscale reads.
 *
 * Usable from C and C++ and from any compiler: under Clang each macro becomes a GNU
 * `annotate` attribute whose arguments are the (constant-expression) bounds, which the
 * fxscale frontend reads with AnnotateAttr::args(); under every other compiler the
 * macros expand to nothing and fx::range() is the identity, so the annotated source is
 * ordinary float code.
 *
 *   FX_RANGE(lo, hi)   on a variable, parameter, struct field (an array: every element) or
 *                      function (its return value): every value it holds lies in [lo, hi].
 *   FX_PRICE(p)        a dictated price: the value of one LSB (hardware I/O, fixed interfaces).
 *   FX_KERNEL          on a function: an entry point to analyse and emit.
 *   FX_WIDE            on a real variable, parameter, struct field (an array: every element)
 *                      or function (its return value): held in a double word (int64_t, 62
 *                      bits and a sign) where one 32-bit word cannot usefully hold its
 *                      dynamic range (an accumulator, a covariance); the products,
 *                      quotients and sums whose result goes straight into it are formed
 *                      in the double word too (in (w * x) * x only the outer product).
 *   fx::range(e,lo,hi) returns e; the tool assumes [lo, hi] for it (reported as an assumption
 *                      and checked at run time by the verification build).
 *   fx::assume(rel)    a statement: rel (comparisons <, <=, >, >= of polynomials in the values
 *                      in scope, joined by &&) holds here, a relation the ranges cannot state
 *                      (a norm bound, |S phi| <= |phi|). The range analysis proves it with Z3
 *                      or assumes it (reported as such; fxscale verify's reference run
 *                      rejects and counts the trials that break it, as it does for
 *                      fx::range), and uses it where it proves an fx::range or an
 *                      annotation, and to narrow x where one side is x or x * x (x <= b,
 *                      x * x <= b): state it after x is computed. A relation no values
 *                      inside their ranges satisfy is an error.
 *   FX_DRAW(kernel)    on a function `void d(P1 &, P2 &, ...)` whose parameters are the
 *                      kernel's, each by non-const reference: `fxscale verify` calls it on
 *                      every set of inputs it draws from the annotations, before quantising,
 *                      to make them satisfy what ranges cannot state (a unit quaternion, a
 *                      valid covariance factor). Not analysed or emitted. A draw it moves
 *                      outside an annotation is a rejected trial.
 *
 * Contract: ../../shared/design/architecture.md, "Annotations". The attribute names
 * ("fx.range", "fx.price", "fx.kernel", "fx.assume"; "fx.draw", "fx.wide" and
 * "fx.relation" added) are part of that contract.
 */
#ifndef FX_ANNOTATE_H
#define FX_ANNOTATE_H

#if defined(__clang__)
#define FX_RANGE(lo, hi) __attribute__((annotate("fx.range", (lo), (hi))))
#define FX_PRICE(p) __attribute__((annotate("fx.price", (p))))
#define FX_KERNEL __attribute__((annotate("fx.kernel")))
#define FX_DRAW(kernel) __attribute__((annotate("fx.draw", #kernel)))
#define FX_WIDE __attribute__((annotate("fx.wide")))
#else
#define FX_RANGE(lo, hi)
#define FX_PRICE(p)
#define FX_KERNEL
#define FX_DRAW(kernel)
#define FX_WIDE
#endif

#ifdef __cplusplus
namespace fx {
/* The tool recognises calls to fx::range by name and reads lo, hi as constants; for a
 * compiler it is the identity. Marked annotate so the frontend can find the declaration
 * even through using-declarations. */
#if defined(__clang__)
__attribute__((annotate("fx.assume")))
#endif
constexpr inline double range(double e, double lo, double hi) {
  return (void)lo, (void)hi, e;
}
/* fx::assume(rel): found by name (and by its annotation) like fx::range; for a compiler it
 * does nothing. */
#if defined(__clang__)
__attribute__((annotate("fx.relation")))
#endif
constexpr inline void assume(bool rel) { (void)rel; }
} // namespace fx
#endif

#endif /* FX_ANNOTATE_H */
