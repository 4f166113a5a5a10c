// Functions of every type (sampled with several inputs and Encode/Decode, calculator programs with
// jumps and integer arithmetic) and mesh decoding (free-form flags, lattices, packed data with
// Decode, patches sharing an edge, truncated data dropped).
#include <gtest/gtest.h>

#include "paint/function.h"
#include "paint/mesh_decode.h"

namespace sinew::paint {
namespace {

using Code = CalculatorOp::Code;

// A sampled function on [0 1]^m with one output in [0 1] and the default Encode.
Function sampled(std::vector<int> size, std::vector<uint32_t> samples, int bits = 8) {
  Function f;
  f.type = 0;
  f.domain.clear();
  for (int n : size) {
    f.domain.insert(f.domain.end(), {0, 1});
    f.encode.insert(f.encode.end(), {0, n - 1.0});
  }
  f.range = f.decode = {0, 1};
  f.size = std::move(size);
  f.samples = std::move(samples);
  f.bitsPerSample = bits;
  return f;
}

TEST(SampledFunction, InterpolatesBetweenSamplesOfOneInput) {
  Function f = sampled({3}, {0, 255, 51});
  double out;
  f.evaluate(0.25, &out);
  EXPECT_DOUBLE_EQ(out, 0.5);
  f.evaluate(0.75, &out);
  EXPECT_DOUBLE_EQ(out, 0.6);
  f.evaluate(1, &out);
  EXPECT_DOUBLE_EQ(out, 0.2);
}

TEST(SampledFunction, TwoInputsBilinearWithDecode) {
  Function f = sampled({2, 2}, {0, 1, 1, 1}, 1);  // (0,0) (1,0) (0,1) (1,1)
  f.range = f.decode = {0, 10};
  double in[2] = {0.5, 0.5}, out;
  f.evaluate(in, &out);
  EXPECT_DOUBLE_EQ(out, 7.5);
  double corner[2] = {0, 0};
  f.evaluate(corner, &out);
  EXPECT_DOUBLE_EQ(out, 0);
}

TEST(SampledFunction, ShortDataReadsAsZero) {
  Function f = sampled({2}, {255});  // the second sample is missing
  double out;
  f.evaluate(1, &out);
  EXPECT_DOUBLE_EQ(out, 0);
}

Function calculator(std::vector<CalculatorOp> program, size_t outputs) {
  Function f;
  f.type = 4;
  for (size_t i = 0; i < outputs; ++i) f.range.insert(f.range.end(), {-100, 100});
  f.program = std::move(program);
  return f;
}

TEST(CalculatorFunction, ArithmeticAndStack) {
  // x -> x x mul, x 2 add
  Function f = calculator({{Code::Dup}, {Code::Dup}, {Code::Mul}, {Code::Exch}, {Code::PushInteger, 2}, {Code::Add}}, 2);
  double out[2];
  f.evaluate(0.5, out);
  EXPECT_DOUBLE_EQ(out[0], 0.25);
  EXPECT_DOUBLE_EQ(out[1], 2.5);
}

TEST(CalculatorFunction, IfElseJumps) {
  // x 0.5 gt { 1 } { 0 } ifelse
  Function f = calculator({{Code::PushNumber, 0.5}, {Code::Gt}, {Code::JumpUnless, 0, 5}, {Code::PushInteger, 1},
                           {Code::Jump, 0, 6}, {Code::PushInteger, 0}},
                          1);
  double out;
  f.evaluate(0.75, &out);
  EXPECT_DOUBLE_EQ(out, 1);
  f.evaluate(0.25, &out);
  EXPECT_DOUBLE_EQ(out, 0);
}

TEST(CalculatorFunction, IntegersAndRoll) {
  std::vector<double> stack = {7, 1, 2, 3};
  ASSERT_TRUE(runCalculator({{Code::PushInteger, 3}, {Code::PushInteger, 1}, {Code::Roll}}, stack));
  EXPECT_EQ(stack, (std::vector<double>{7, 3, 1, 2}));
  stack = {};
  ASSERT_TRUE(runCalculator({{Code::PushInteger, 7}, {Code::PushInteger, 2}, {Code::Idiv}, {Code::PushInteger, 1},
                             {Code::PushInteger, 3}, {Code::Bitshift}},
                            stack));
  EXPECT_EQ(stack, (std::vector<double>{3, 8}));
}

TEST(CalculatorFunction, FailuresGiveZeros) {
  std::vector<double> stack;
  EXPECT_FALSE(runCalculator({{Code::Pop}}, stack));
  EXPECT_FALSE(runCalculator({{Code::PushNumber, 1.5}, {Code::PushInteger, 2}, {Code::Idiv}}, stack));
  Function f = calculator({{Code::Pop}, {Code::Pop}}, 1);
  double out = 5;
  f.evaluate(0.5, &out);
  EXPECT_DOUBLE_EQ(out, 0);
}

Shading meshShading(int type) {
  Shading s;
  s.type = type;
  s.space.family = ColorSpaceFamily::DeviceGray;
  s.space.count = 1;
  return s;
}

TEST(MeshDecode, FreeFormFlagsShareEdges) {
  Shading s = meshShading(4);
  MeshSource source;
  // f x y gray: a triangle, then flag 1 (edge b c) and flag 2 (edge a c).
  source.numbers = {0, 0, 0, 0.1, 0, 10, 0, 0.2, 0, 0, 10, 0.3, 1, 10, 10, 0.4, 2, 20, 20, 0.5};
  decodeMesh(s, source, 0, 100);
  ASSERT_EQ(s.triangles.size(), 9u);
  EXPECT_FLOAT_EQ(s.triangles[3].values[0], 0.2f);  // b c d
  EXPECT_FLOAT_EQ(s.triangles[5].values[0], 0.4f);
  EXPECT_FLOAT_EQ(s.triangles[6].values[0], 0.2f);  // flag 2: a (still b of the first) c d
  EXPECT_FLOAT_EQ(s.triangles[7].values[0], 0.4f);
  EXPECT_DOUBLE_EQ(s.triangles[8].point.x, 20);
}

TEST(MeshDecode, MissingVerticesAreReported) {
  Shading s = meshShading(4);
  MeshSource source;
  source.numbers = {0, 0, 0, 0.1, 0, 10, 0, 0.2, 0, 0};
  EXPECT_EQ(decodeMesh(s, source, 0, 100), MeshDecodeResult::LeftOver);
  EXPECT_TRUE(s.triangles.empty());
  source.numbers = {0, 0, 0, 0.1, 0, 10, 0, 0.2, 0, 0, 10, 0.3};
  EXPECT_EQ(decodeMesh(s, source, 0, 100), MeshDecodeResult::Complete);
  source.numbers.push_back(1);  // a flag without its vertex
  s.triangles.clear();
  EXPECT_EQ(decodeMesh(s, source, 0, 100), MeshDecodeResult::LeftOver);
}

TEST(MeshDecode, PackedTrailingBytesAreReported) {
  Shading s = meshShading(5);
  MeshSource source;
  source.packed = true;
  source.bitsPerCoordinate = 4, source.bitsPerComponent = 4;
  source.decode = {0, 15, 0, 15, 0, 1};
  source.bytes = {0x12, 0x30, 0x45, 0x60};  // 4 vertices of 12 bits: 2 rows of 2 in 6 bytes
  EXPECT_EQ(decodeMesh(s, source, 2, 100), MeshDecodeResult::LeftOver);
  source.bytes.insert(source.bytes.end(), {0x78, 0x9a});
  s.triangles.clear();
  EXPECT_EQ(decodeMesh(s, source, 2, 100), MeshDecodeResult::Complete);
  EXPECT_EQ(s.triangles.size(), 6u);
  source.bytes.push_back(0);
  s.triangles.clear();
  EXPECT_EQ(decodeMesh(s, source, 2, 100), MeshDecodeResult::LeftOver);
  s.triangles.clear();
  source.bytes.pop_back();
  EXPECT_EQ(decodeMesh(s, source, 2, 1), MeshDecodeResult::Complete);  // the limit stops between rows
}

TEST(MeshDecode, LatticeRowsMakeTriangles) {
  Shading s = meshShading(5);
  MeshSource source;
  for (int row = 0; row < 3; ++row)
    for (int column = 0; column < 3; ++column) source.numbers.insert(source.numbers.end(), {double(column), double(row), 0.5});
  decodeMesh(s, source, 3, 100);
  EXPECT_EQ(s.triangles.size(), 3u * 8);
}

TEST(MeshDecode, PackedDataThroughDecode) {
  Shading s = meshShading(4);
  MeshSource source;
  source.packed = true;
  source.bitsPerFlag = 8, source.bitsPerCoordinate = 8, source.bitsPerComponent = 8;
  source.decode = {0, 255, 0, 510, 0, 1};
  source.bytes = {0, 10, 20, 255, 0, 30, 40, 0, 0, 50, 60, 51};
  decodeMesh(s, source, 0, 100);
  ASSERT_EQ(s.triangles.size(), 3u);
  EXPECT_DOUBLE_EQ(s.triangles[0].point.x, 10);
  EXPECT_DOUBLE_EQ(s.triangles[0].point.y, 40);
  EXPECT_FLOAT_EQ(s.triangles[2].values[0], 0.2f);
}

TEST(MeshDecode, CoonsPatchesShareAnEdge) {
  Shading s = meshShading(6);
  MeshSource source;
  source.numbers = {0};
  for (int k = 0; k < 12; ++k) source.numbers.insert(source.numbers.end(), {double(k), double(k * 2)});
  source.numbers.insert(source.numbers.end(), {0.1, 0.2, 0.3, 0.4});
  source.numbers.push_back(2);  // the next patch starts from the first one's D3 side
  for (int k = 0; k < 8; ++k) source.numbers.insert(source.numbers.end(), {100.0 + k, 0});
  source.numbers.insert(source.numbers.end(), {0.7, 0.8});
  decodeMesh(s, source, 0, 100);
  ASSERT_EQ(s.patches.size(), 2u);
  EXPECT_DOUBLE_EQ(s.patches[1].points[0][0].x, 6);  // the first patch's p33
  EXPECT_DOUBLE_EQ(s.patches[1].points[0][3].x, 9);  // its p30
  EXPECT_FLOAT_EQ(s.patches[1].corners[0][0], 0.3f);
  EXPECT_FLOAT_EQ(s.patches[1].corners[1][0], 0.4f);
  EXPECT_FLOAT_EQ(s.patches[1].corners[3][0], 0.8f);
}

TEST(MeshDecode, FlagsOutOfRangeAreReported) {
  Shading s = meshShading(6);
  MeshSource source;
  source.numbers = {0};
  for (int k = 0; k < 12; ++k) source.numbers.insert(source.numbers.end(), {double(k), 0});
  source.numbers.insert(source.numbers.end(), {0, 0, 0, 0});
  EXPECT_EQ(decodeMesh(s, source, 0, 100), MeshDecodeResult::Complete);
  source.numbers.push_back(187);  // the fuzzer's finding: no edge 187
  for (int k = 0; k < 10; ++k) source.numbers.push_back(1);
  s.patches.clear();
  EXPECT_EQ(decodeMesh(s, source, 0, 100), MeshDecodeResult::LeftOver);
  Shading t = meshShading(4);
  source.numbers = {3, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0};
  EXPECT_EQ(decodeMesh(t, source, 0, 100), MeshDecodeResult::LeftOver);
}

TEST(MeshDecode, CoonsInteriorOfAFlatSquareIsBilinear) {
  MeshPatch p;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) p.points[i][j] = {double(i), double(j)};
  p.points[1][1] = p.points[2][2] = {99, 99};
  completeCoonsPatch(p);
  EXPECT_NEAR(p.points[1][1].x, 1, 1e-12);
  EXPECT_NEAR(p.points[2][2].y, 2, 1e-12);
  EXPECT_NEAR(p.points[1][2].y, 2, 1e-12);
}

}  // namespace
}  // namespace sinew::paint
