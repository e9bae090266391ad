#ifndef mfRandom_h
#define mfRandom_h
// The kernel's seeded random numbers (random initial frame fields, the start vector of the
// eigenvalue iteration): SplitMix64 (Steele, Lea and Flood 2014), written out rather than taken
// from <random> so that a seed gives the same numbers on every platform and standard library.
namespace mf {
class SplitMix
{
public:
  explicit SplitMix(unsigned long long s) : State(s) {}
  unsigned long long next()
  {
    unsigned long long z = (this->State += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  /// Uniform in [0, 1) with 53 random bits.
  double uniform() { return static_cast<double>(this->next() >> 11) * 0x1.0p-53; }

private:
  unsigned long long State;
};
} // namespace mf

#endif
