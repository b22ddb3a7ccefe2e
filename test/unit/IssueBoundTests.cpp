// The issue bound's loop finder and instruction classes on a hand-made
// disassembly in objdump's form (-d -C --no-show-raw-insn).
#include "brdf/IssueBound.h"
#include <catch2/catch.hpp>

using namespace brdf;

static const char *kListing = R"(
0000000000401000 <other::detail::batch<int>(int)>:
  401000:	vmulps %zmm0,%zmm0,%zmm0
  401006:	jne    401000 <other::detail::batch<int>(int)>

0000000000401100 <brdf::bench_v1::detail::batch<x>(y)>:
  401100:	push   %rbp
  401101:	vmovups (%rdi),%zmm1
  401107:	vfmadd231ps %zmm1,%zmm2,%zmm3
  40110d:	vmulps %zmm3,%zmm3,%zmm4
  401113:	vaddps %zmm4,%zmm1,%zmm5
  401119:	vmaxps %zmm5,%zmm1,%zmm6
  40111f:	vdivps %zmm6,%zmm1,%zmm7
  401125:	vsqrtpd %ymm0,%ymm1
  401129:	vpermt2ps %zmm7,%zmm8,%zmm9
  40112f:	jne    401150 <brdf::bench_v1::detail::batch<x>(y)+0x50>
  401131:	vdivpd %xmm2,%xmm3,%xmm4
  401135:	sub    $0x1,%eax
  401138:	jne    401131 <brdf::bench_v1::detail::batch<x>(y)+0x31>
  40113a:	vmovups %zmm9,(%rsi)
  401140:	add    $0x40,%rsi
  401144:	cmp    %rdx,%rsi
  401147:	jb     401101 <brdf::bench_v1::detail::batch<x>(y)+0x1>
  40114d:	ret
  401150:	vmulps %zmm9,%zmm9,%zmm9
  401156:	jmp    401113 <brdf::bench_v1::detail::batch<x>(y)+0x13>
)";

TEST_CASE("the issue bound counts the largest loop of the named function", "[bench]") {
  auto loop = largestLoopIssueCount(kListing, "bench_v1::detail::batch<");
  REQUIRE(loop);
  // 401101 .. 401147: the cold block at 401150 jumps back over the return,
  // so its range is not the loop; the vdivpd loop inside is.
  CHECK(loop->instructions == 16);
  CHECK(loop->jumpsInside == 2); // the forward one to the cold block and the inner loop's
  // The load and the store are not on the vector pipes; the rest are.
  CHECK(loop->vector == 8);
  CHECK(loop->multiplies == 2);
  CHECK(loop->adds == 2);
  // vdivps zmm 2.5, vsqrtpd ymm 7.5 / 2, vdivpd xmm 4.0 / 4.
  CHECK(loop->dividerCycles == Approx(2.5 + 3.75 + 1.0));
  CHECK(loop->cycles() == Approx(7.25));
  CHECK_FALSE(largestLoopIssueCount(kListing, "bench_v2::detail::batch<"));
}

TEST_CASE("the issue bound is the busiest of the model's pipes", "[bench]") {
  LoopIssueCount c;
  c.vector = 40;
  c.multiplies = 24;
  c.adds = 6;
  CHECK(c.cycles() == Approx(12)); // 24 multiplies on 2 pipes
  c.vector = 60;
  CHECK(c.cycles() == Approx(15)); // 60 vector instructions on 4 pipes
  c.dividerCycles = 20;
  CHECK(c.cycles() == Approx(20));
}
