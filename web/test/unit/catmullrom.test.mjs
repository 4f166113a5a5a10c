import { test } from 'node:test';
import assert from 'node:assert/strict';
import { catmullrom } from '../../src/catmullrom.js';

test('at the key times the keys themselves come out', () => {
  const keys = [[0, 10], [4, 20], [10, 0]];
  assert.deepEqual(catmullrom(keys, 0), [0, 10]);
  assert.deepEqual(catmullrom(keys, 1), [4, 20]);
  assert.deepEqual(catmullrom(keys, 2), [10, 0]);
});

test('between two keys (end keys duplicated) the in-between follows the Hermite weights', () => {
  // With two keys a, b and ends duplicated: value(s) = a + (b - a)(s + 3s^2 - 2s^3) / 2.
  assert.equal(catmullrom([0, 8], 0.5), 4);
  assert.ok(Math.abs(catmullrom([0, 8], 0.25) - 8 * (0.25 + 3 / 16 - 2 / 64) / 2) < 1e-12);
});

test('in the middle of four keys it is the uniform Catmull-Rom spline', () => {
  const keys = [0, 1, 4, 9];
  // s = 0.5 between keys 1 and 4: (-p0 + 9 p1 + 9 p2 - p3) / 16
  assert.equal(catmullrom(keys, 1.5), (-0 + 9 * 1 + 9 * 4 - 9) / 16);
});

test('t is clamped; nested arrays are interpolated element by element; bad keys throw', () => {
  assert.deepEqual(catmullrom([[[1, 2]], [[3, 4]]], 7), [[3, 4]]);
  assert.equal(catmullrom([2, 6], -3), 2);
  assert.throws(() => catmullrom([1], 0), RangeError);
  assert.throws(() => catmullrom([[1, 2], [1]], 0), RangeError);
});
