// `keys t catmullrom value` in JavaScript, exactly as sinew computes it (skeletal/
// interpolation.cpp): keys at times 0..n-1, t clamped, end keys duplicated, uniform
// Catmull-Rom. Keys are numbers or (nested) arrays of numbers, all of one shape.

export function sameShape(a, b) {
  if (Array.isArray(a) !== Array.isArray(b)) return false;
  if (!Array.isArray(a)) return typeof a === 'number' && typeof b === 'number';
  return a.length === b.length && a.every((x, i) => sameShape(x, b[i]));
}

function blend(four, weights) {
  if (!Array.isArray(four[0])) return four.reduce((sum, v, i) => sum + weights[i] * v, 0);
  return four[0].map((_, j) => blend(four.map((k) => k[j]), weights));
}

export function catmullrom(keys, t) {
  if (keys.length < 2 || Number.isNaN(t)) throw new RangeError('catmullrom: rangecheck');
  if (!keys.every((k) => sameShape(k, keys[0]))) throw new RangeError('catmullrom: keys of different shapes');
  const last = keys.length - 1;
  t = Math.min(Math.max(t, 0), last);
  const i = Math.min(Math.floor(t), keys.length - 2);
  const s = t - i, s2 = s * s, s3 = s2 * s;
  const four = [keys[i === 0 ? 0 : i - 1], keys[i], keys[i + 1], keys[Math.min(i + 2, last)]];
  const weights = [0.5 * (-s + 2 * s2 - s3), 0.5 * (2 - 5 * s2 + 3 * s3), 0.5 * (s + 4 * s2 - 3 * s3), 0.5 * (-s2 + s3)];
  return blend(four, weights);
}
