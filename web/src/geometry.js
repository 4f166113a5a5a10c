// Points, cubic Béziers, and the fitting of digitized (freehand) input to cubic Béziers by
// Schneider's algorithm ("An Algorithm for Automatically Fitting Digitized Curves", Graphics
// Gems, 1990): least-squares fit of one cubic to the points with chord-length parameters,
// refined by Newton-Raphson reparameterization, split at the worst point when the error stays
// above the tolerance. A curve is [p0, c1, c2, p3]; points are {x, y}.

export const add = (a, b) => ({ x: a.x + b.x, y: a.y + b.y });
export const sub = (a, b) => ({ x: a.x - b.x, y: a.y - b.y });
export const scale = (a, s) => ({ x: a.x * s, y: a.y * s });
export const dot = (a, b) => a.x * b.x + a.y * b.y;
export const dist = (a, b) => Math.hypot(a.x - b.x, a.y - b.y);
const normalize = (a) => {
  const l = Math.hypot(a.x, a.y);
  return l > 0 ? { x: a.x / l, y: a.y / l } : { x: 0, y: 0 };
};

export function bezierPoint([p0, p1, p2, p3], t) {
  const s = 1 - t;
  const a = s * s * s, b = 3 * s * s * t, c = 3 * s * t * t, d = t * t * t;
  return { x: a * p0.x + b * p1.x + c * p2.x + d * p3.x, y: a * p0.y + b * p1.y + c * p2.y + d * p3.y };
}

function bezierDerivative([p0, p1, p2, p3]) {
  return [scale(sub(p1, p0), 3), scale(sub(p2, p1), 3), scale(sub(p3, p2), 3)];
}

function quadraticPoint([q0, q1, q2], t) {
  const s = 1 - t;
  return { x: s * s * q0.x + 2 * s * t * q1.x + t * t * q2.x, y: s * s * q0.y + 2 * s * t * q1.y + t * t * q2.y };
}

// Points closer than `minDistance` to the previous kept point are dropped (a resting pen).
export function dedupe(points, minDistance = 0.5) {
  const kept = [];
  for (const p of points) {
    if (kept.length === 0 || dist(kept[kept.length - 1], p) >= minDistance) kept.push(p);
  }
  if (kept.length > 1 && points.length && dist(kept[kept.length - 1], points[points.length - 1]) > 0) {
    kept[kept.length - 1] = points[points.length - 1];
  }
  return kept;
}

// Fits `points` (at least two) with cubic Béziers whose distance to every point is at most
// `tolerance`. Returns an array of curves joined end to start, tangent-continuous at the joins.
export function fitCurves(points, tolerance) {
  const pts = dedupe(points);
  if (pts.length < 2) return [];
  const n = pts.length;
  const leftTangent = normalize(sub(pts[1], pts[0]));
  const rightTangent = normalize(sub(pts[n - 2], pts[n - 1]));
  const curves = [];
  fitCubic(pts, 0, n - 1, leftTangent, rightTangent, tolerance * tolerance, curves, 0);
  return curves;
}

function fitCubic(pts, first, last, tHat1, tHat2, errorSquared, out, depth) {
  const count = last - first + 1;
  if (count === 2) {
    const d = dist(pts[first], pts[last]) / 3;
    out.push([pts[first], add(pts[first], scale(tHat1, d)), add(pts[last], scale(tHat2, d)), pts[last]]);
    return;
  }
  let u = chordLengthParameters(pts, first, last);
  let curve = generateBezier(pts, first, last, u, tHat1, tHat2);
  let { maxError, splitPoint } = computeMaxError(pts, first, last, curve, u);
  if (maxError < errorSquared) { out.push(curve); return; }
  // Close enough to try reparameterizing. Schneider's bound is four times the squared
  // tolerance; chord-length parameters of a hand's uneven speed are often further off than
  // that, so up to twenty times the distance is refined before splitting (fewer pieces).
  if (maxError < errorSquared * 400) {
    for (let i = 0; i < 20; i++) {
      u = reparameterize(pts, first, last, u, curve);
      curve = generateBezier(pts, first, last, u, tHat1, tHat2);
      ({ maxError, splitPoint } = computeMaxError(pts, first, last, curve, u));
      if (maxError < errorSquared) { out.push(curve); return; }
    }
  }
  if (depth > 32) { out.push(curve); return; }
  const centerTangent = normalize(sub(pts[splitPoint - 1], pts[splitPoint + 1]));
  fitCubic(pts, first, splitPoint, tHat1, centerTangent, errorSquared, out, depth + 1);
  fitCubic(pts, splitPoint, last, scale(centerTangent, -1), tHat2, errorSquared, out, depth + 1);
}

// The least-squares control points for given end tangents (Schneider's GenerateBezier).
function generateBezier(pts, first, last, u, tHat1, tHat2) {
  const p0 = pts[first], p3 = pts[last];
  let c00 = 0, c01 = 0, c11 = 0, x0 = 0, x1 = 0;
  for (let i = 0; i < u.length; i++) {
    const t = u[i], s = 1 - t;
    const b0 = s * s * s, b1 = 3 * t * s * s, b2 = 3 * t * t * s, b3 = t * t * t;
    const a1 = scale(tHat1, b1), a2 = scale(tHat2, b2);
    c00 += dot(a1, a1); c01 += dot(a1, a2); c11 += dot(a2, a2);
    const tmp = sub(pts[first + i], add(scale(p0, b0 + b1), scale(p3, b2 + b3)));
    x0 += dot(a1, tmp); x1 += dot(a2, tmp);
  }
  const det = c00 * c11 - c01 * c01;
  let alpha1 = 0, alpha2 = 0;
  if (Math.abs(det) > 1e-12) {
    alpha1 = (x0 * c11 - c01 * x1) / det;
    alpha2 = (c00 * x1 - x0 * c01) / det;
  }
  const segLength = dist(p0, p3), epsilon = 1e-6 * segLength;
  if (alpha1 < epsilon || alpha2 < epsilon) {
    // Fall back to the heuristic of Wu/Barsky: a third of the chord along each tangent.
    alpha1 = alpha2 = segLength / 3;
  }
  return [p0, add(p0, scale(tHat1, alpha1)), add(p3, scale(tHat2, alpha2)), p3];
}

function chordLengthParameters(pts, first, last) {
  const u = [0];
  for (let i = first + 1; i <= last; i++) u.push(u[u.length - 1] + dist(pts[i], pts[i - 1]));
  const total = u[u.length - 1] || 1;
  return u.map((v) => v / total);
}

function reparameterize(pts, first, last, u, curve) {
  return u.map((t, i) => newtonRaphsonRoot(curve, pts[first + i], t));
}

// One Newton-Raphson step towards the parameter of the curve point nearest to `p`.
function newtonRaphsonRoot(curve, p, u) {
  const d1 = bezierDerivative(curve);
  const d2 = [scale(sub(d1[1], d1[0]), 2), scale(sub(d1[2], d1[1]), 2)];
  const q = bezierPoint(curve, u);
  const q1 = quadraticPoint(d1, u);
  const q2 = { x: (1 - u) * d2[0].x + u * d2[1].x, y: (1 - u) * d2[0].y + u * d2[1].y };
  const diff = sub(q, p);
  const numerator = dot(diff, q1);
  const denominator = dot(q1, q1) + dot(diff, q2);
  if (denominator === 0) return u;
  return Math.min(1, Math.max(0, u - numerator / denominator));
}

function computeMaxError(pts, first, last, curve, u) {
  let maxError = 0, splitPoint = Math.floor((last - first + 1) / 2) + first;
  for (let i = first + 1; i < last; i++) {
    const p = bezierPoint(curve, u[i - first]);
    const d = (p.x - pts[i].x) ** 2 + (p.y - pts[i].y) ** 2;
    if (d >= maxError) { maxError = d; splitPoint = i; }
  }
  return { maxError, splitPoint };
}

// The distance from `p` to the curve, by sampling (good to a fraction of a unit at UI scales).
export function distanceToCurve(curve, p, samples = 48) {
  let best = Infinity;
  let prev = curve[0];
  for (let i = 1; i <= samples; i++) {
    const q = bezierPoint(curve, i / samples);
    best = Math.min(best, distanceToSegment(p, prev, q));
    prev = q;
  }
  return best;
}

export function distanceToSegment(p, a, b) {
  const ab = sub(b, a), len2 = dot(ab, ab);
  const t = len2 > 0 ? Math.min(1, Math.max(0, dot(sub(p, a), ab) / len2)) : 0;
  return dist(p, add(a, scale(ab, t)));
}
