#include <math.h>
#include <stdio.h>
#include <stdint.h>
#include <string.h>
// Hashes libm results over 1e6 arguments: different hashes under different GLIBC_TUNABLES
// mean glibc's CPU dispatch picked bodies that round differently.
int main(void){
  uint64_t h[5] = {0}; uint64_t s = 88172645463325252ull; int diff = 0;
  for (int i = 0; i < 1000000; i++) {
    s ^= s << 13; s ^= s >> 7; s ^= s << 17;
    double x = (double)(s >> 11) / 9007199254740992.0 * 40 - 20;
    double r[5] = {exp(x), log(fabs(x) + 1e-300), sin(x * 1000), cos(x * 1000), pow(fabs(x), 0.37)};
    for (int k = 0; k < 5; k++) { uint64_t u; memcpy(&u, &r[k], 8); h[k] = h[k] * 1099511628211ull ^ u; }
  }
  printf("exp %016llx log %016llx sin %016llx cos %016llx pow %016llx\n", (unsigned long long)h[0], (unsigned long long)h[1], (unsigned long long)h[2], (unsigned long long)h[3], (unsigned long long)h[4]);
}
