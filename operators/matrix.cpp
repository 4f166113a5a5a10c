// Coordinate system and matrix operators (PLRM 8.1 "Coordinate System and Matrix Operators").
#include <cmath>

#include "graphics/geometry.h"
#include "operators/graphics_state.h"
#include "operators/internal.h"

namespace sinew::operators {

using namespace interp;

Matrix matrixFromArray(const Object& a) {
  if (!a.isArrayLike()) throwError(ErrorCode::typecheck);
  checkReadable(a);
  if (a.size != 6) throwError(ErrorCode::rangecheck);
  double v[6];
  for (int i = 0; i < 6; ++i) {
    const Object& e = arrayData(a)[i];
    if (!e.isNumber()) throwError(ErrorCode::typecheck);
    v[i] = e.number();
  }
  return {v[0], v[1], v[2], v[3], v[4], v[5]};
}

void storeMatrix(Interpreter& I, const Object& a, const Matrix& m) {
  double v[6] = {m.a, m.b, m.c, m.d, m.tx, m.ty};
  I.vm.noteChange(a.array);
  for (int i = 0; i < 6; ++i) arrayData(a)[i] = Object::makeReal(static_cast<float>(v[i]));
}

Point pointOperand(Interpreter& I, size_t i) {
  double y = I.numberOperand(i), x = I.numberOperand(i + 1);
  return {x, y};
}

namespace {

GraphicsContext& G(Interpreter& I) { return graphicsOf(I); }

// The matrix operand at i, checked writable with 6 elements (for operators that fill it in).
Object& matrixOperand(Interpreter& I, size_t i) {
  Object& a = I.operandOfType(i, Type::Array);
  checkWritable(a);
  if (a.size != 6) throwError(ErrorCode::rangecheck);
  return a;
}

bool topIsMatrix(Interpreter& I) { return I.count() > 0 && I.operand(0).isArrayLike(); }

// The inverse as Ghostscript computes it from a single-precision matrix: products rounded to
// single precision (so that its results reproduce the Adobe test suite's), and each element
// rounded as it is stored.
float singleDeterminant(const Matrix& m) { return toSingle(toSingle(m.a * m.d) - toSingle(m.b * m.c)); }

Matrix psInverse(const Matrix& matrix) {
  Matrix m = graphics::singlePrecision(matrix);
  Matrix r;
  if (m.b == 0 && m.c == 0) {
    if (m.a == 0 || m.d == 0) throwError(ErrorCode::undefinedresult);
    float ia = toSingle(1.0 / m.a), id = toSingle(1.0 / m.d);
    r = {ia, 0, 0, id, toSingle(-ia * toSingle(m.tx)), toSingle(-id * toSingle(m.ty))};
    return r;
  }
  double det = singleDeterminant(m);
  if (det == 0 || !std::isfinite(det)) throwError(ErrorCode::undefinedresult);
  r.a = toSingle(m.d / det);
  r.b = toSingle(-m.b / det);
  r.c = toSingle(-m.c / det);
  r.d = toSingle(m.a / det);
  r.tx = toSingle((toSingle(m.ty * m.c) - toSingle(m.tx * m.d)) / det);
  r.ty = toSingle((toSingle(m.tx * m.b) - toSingle(m.ty * m.a)) / det);
  return r;
}

// A distance through the matrix, as gs_distance_transform (double arithmetic throughout).
Point psTransformDelta(const Matrix& m, Point p) {
  Point r{p.x * m.a, p.y * m.d};
  if (m.c != 0) r.x += p.y * m.c;
  if (m.b != 0) r.y += p.x * m.b;
  return r;
}

// Inverse mapping of a point (with translation) or a distance, as gs_point_transform_inverse and
// gs_distance_transform_inverse: an axis-aligned or axis-swapping matrix divides, anything else
// goes through the inverse matrix (points, and distances in the CTM, whose inverse Ghostscript
// keeps) or through the determinant (distances in a matrix operand).
enum class InverseOf { Point, Distance, CtmDistance };

Point inverseMap(const Matrix& matrix, Point p, InverseOf kind) {
  Matrix m = graphics::singlePrecision(matrix);
  double tx = kind == InverseOf::Point ? m.tx : 0, ty = kind == InverseOf::Point ? m.ty : 0;
  if (m.b == 0 && m.c == 0) {
    if (m.a == 0 || m.d == 0) throwError(ErrorCode::undefinedresult);
    return {(p.x - tx) / m.a, (p.y - ty) / m.d};
  }
  if (m.a == 0 && m.d == 0) return {(p.y - ty) / m.b, (p.x - tx) / m.c};
  if (kind == InverseOf::Point) return transformPoint(psInverse(m), p);
  if (kind == InverseOf::CtmDistance) return psTransformDelta(psInverse(m), p);
  double det = singleDeterminant(m);
  if (det == 0 || !std::isfinite(det)) throwError(ErrorCode::undefinedresult);
  return {(p.x * m.d - p.y * m.c) / det, (p.y * m.a - p.x * m.b) / det};
}

void checkFinite(const Matrix& m) {
  for (double v : {m.a, m.b, m.c, m.d, m.tx, m.ty})
    if (!std::isfinite(v)) throwError(ErrorCode::undefinedresult);
}

// - matrix matrix
void opMatrix(Interpreter& I) {
  Object a = I.vm.newArray(6);
  storeMatrix(I, a, Matrix());
  I.push(a);
}

// - initmatrix -
void opInitmatrix(Interpreter& I) { G(I).gs.ctm = G(I).defaultMatrix(); }

// matrix identmatrix matrix
void opIdentmatrix(Interpreter& I) { storeMatrix(I, matrixOperand(I, 0), Matrix()); }

// matrix defaultmatrix matrix
void opDefaultmatrix(Interpreter& I) { storeMatrix(I, matrixOperand(I, 0), G(I).defaultMatrix()); }

// matrix currentmatrix matrix
void opCurrentmatrix(Interpreter& I) { storeMatrix(I, matrixOperand(I, 0), G(I).gs.ctm); }

// matrix setmatrix -
void opSetmatrix(Interpreter& I) {
  Matrix m = matrixFromArray(I.operand(0));
  checkFinite(m);
  G(I).gs.ctm = graphics::singlePrecision(m);
  I.pop();
}

// Applies `m` before the CTM (tx ty translate, sx sy scale, angle rotate, matrix concat), or,
// with a matrix operand on top, stores m there instead.
void transformOrStore(Interpreter& I, const Matrix& m, size_t operands) {
  if (topIsMatrix(I)) {
    Object a = matrixOperand(I, 0);
    storeMatrix(I, a, m);
    I.pop(operands + 1);
    I.push(a);
    return;
  }
  Matrix ctm = concat(m, G(I).gs.ctm);
  checkFinite(ctm);
  G(I).gs.ctm = graphics::singlePrecision(ctm);
  I.pop(operands);
}

// tx ty translate - ; tx ty matrix translate matrix
void opTranslate(Interpreter& I) {
  if (!I.operand(0).isNumber() || !I.operand(1).isNumber()) I.need(3);  // the matrix form
  size_t at = topIsMatrix(I) ? 1 : 0;
  Point t = pointOperand(I, at);
  transformOrStore(I, Matrix::translation(t.x, t.y), 2);
}

// sx sy scale - ; sx sy matrix scale matrix
void opScale(Interpreter& I) {
  if (!I.operand(0).isNumber() || !I.operand(1).isNumber()) I.need(3);  // the matrix form
  size_t at = topIsMatrix(I) ? 1 : 0;
  Point s = pointOperand(I, at);
  transformOrStore(I, Matrix::scaling(s.x, s.y), 2);
}

// angle rotate - ; angle matrix rotate matrix
void opRotate(Interpreter& I) {
  if (!I.operand(0).isNumber()) I.need(2);  // the matrix form
  size_t at = topIsMatrix(I) ? 1 : 0;
  double angle = I.numberOperand(at);
  transformOrStore(I, Matrix::rotation(angle), 1);
}

// matrix concat -
void opConcat(Interpreter& I) {
  Matrix m = matrixFromArray(I.operand(0));
  Matrix ctm = concat(m, G(I).gs.ctm);
  checkFinite(ctm);
  G(I).gs.ctm = graphics::singlePrecision(ctm);
  I.pop();
}

// matrix1 matrix2 matrix3 concatmatrix matrix3
// As gs, the operands are read from the bottom up: matrix1, matrix2, then the result.
void opConcatmatrix(Interpreter& I) {
  Matrix m1 = matrixFromArray(I.operand(2)), m2 = matrixFromArray(I.operand(1));
  Object dst = matrixOperand(I, 0);
  storeMatrix(I, dst, concat(m1, m2));
  I.pop(3);
  I.push(dst);
}

// matrix1 matrix2 invertmatrix matrix2
void opInvertmatrix(Interpreter& I) {
  Object dst = matrixOperand(I, 0);
  Matrix m = matrixFromArray(I.operand(1));
  storeMatrix(I, dst, psInverse(m));
  I.pop(2);
  I.push(dst);
}

enum class PointMap { Transform, DTransform, ITransform, IDTransform };

template <PointMap Kind>
void mapPoint(Interpreter& I) {
  Matrix m;
  size_t at = 0;
  bool ofCtm = !topIsMatrix(I);
  // As gs: with a matrix on top, three operands are counted, then the matrix is read, then the
  // point (so `(a) (b) [1 2] transform` is a rangecheck).
  if (I.count() < (ofCtm ? 2u : 3u)) throwError(ErrorCode::stackunderflow);
  if (ofCtm) {
    m = G(I).gs.ctm;
  } else {
    m = matrixFromArray(I.operand(0));
    at = 1;
  }
  Point p = pointOperand(I, at);
  Point r;
  switch (Kind) {
    case PointMap::Transform: r = transformPoint(graphics::singlePrecision(m), p); break;
    case PointMap::DTransform: r = psTransformDelta(graphics::singlePrecision(m), p); break;
    case PointMap::ITransform: r = inverseMap(m, p, InverseOf::Point); break;
    case PointMap::IDTransform: r = inverseMap(m, p, ofCtm ? InverseOf::CtmDistance : InverseOf::Distance); break;
  }
  I.pop(at + 2);
  I.push(realResult(r.x));
  I.push(realResult(r.y));
}

// translate, scale and rotate take an optional matrix, so they declare the count of their short
// form and count again when the top is not a number (as Ghostscript); transform and its kin
// (x y [matrix]): the top is a number or a matrix; the body counts and checks the rest.
using namespace operand;
constexpr OperandTypes kPointOrMatrix = {Number | Array};
const OperatorDef kMatrixOperators[] = {
    {"matrix", opMatrix}, {"initmatrix", opInitmatrix}, {"identmatrix", opIdentmatrix, 1},
    {"defaultmatrix", opDefaultmatrix, 1}, {"currentmatrix", opCurrentmatrix, 1},
    {"setmatrix", opSetmatrix, 1}, {"translate", opTranslate, 2}, {"scale", opScale, 2},
    {"rotate", opRotate, 1}, {"concat", opConcat, 1}, {"concatmatrix", opConcatmatrix, 3},
    {"invertmatrix", opInvertmatrix, 2},
    {"transform", mapPoint<PointMap::Transform>, 1, kPointOrMatrix},
    {"dtransform", mapPoint<PointMap::DTransform>, 1, kPointOrMatrix},
    {"itransform", mapPoint<PointMap::ITransform>, 1, kPointOrMatrix},
    {"idtransform", mapPoint<PointMap::IDTransform>, 1, kPointOrMatrix},
};

}  // namespace

// A point through the matrix in Ghostscript's order of operations: each product rounded to single
// precision and added to the translation at single precision, then the cross term (skipped when
// zero) added at double.
Point transformPoint(const Matrix& m, Point p) {
  Point r{toSingle(toSingle(p.x * m.a) + toSingle(m.tx)), toSingle(toSingle(p.y * m.d) + toSingle(m.ty))};
  if (m.c != 0) r.x += toSingle(p.y * m.c);
  if (m.b != 0) r.y += toSingle(p.x * m.b);
  return r;
}

Point inverseTransform(const Matrix& m, Point device) { return inverseMap(m, device, InverseOf::Point); }

void registerMatrixOperators(Interpreter& I) { I.registerOperators(kMatrixOperators); }

}  // namespace sinew::operators
