// A fuzz input read as numbers: past its end every byte reads 0, so a short input
// is a valid one (and the corpus stays valid when a target reads more).
#pragma once

#include <cstddef>
#include <cstdint>

struct Bytes {
  const uint8_t* p;
  size_t n;
  uint8_t byte() { return n ? (--n, *p++) : 0; }
  double unit() { return (byte() * 256 + byte()) / 65535.0; }  // [0, 1]
  double in(double a, double b) { return a + (b - a) * unit(); }
  double coord() { return in(-10, 10); }
  // A weight: mostly in [0.1, 10.3], sometimes 0 or negative (to be refused).
  double weight() { const uint8_t b = byte(); return b == 255 ? 0.0 : b == 254 ? -1.0 : 0.1 + b / 25.0; }
};
