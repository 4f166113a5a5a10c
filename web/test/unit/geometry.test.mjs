import { test } from 'node:test';
import assert from 'node:assert/strict';
import { fitCurves, bezierPoint, distanceToCurve } from '../../src/geometry.js';

const maxDistance = (curves, points) =>
  Math.max(...points.map((p) => Math.min(...curves.map((c) => distanceToCurve(c, p, 200)))));

test('points sampled from one cubic are fitted by one cubic within the tolerance', () => {
  const curve = [{ x: 0, y: 0 }, { x: 30, y: 80 }, { x: 90, y: 80 }, { x: 120, y: 0 }];
  const points = Array.from({ length: 60 }, (_, i) => bezierPoint(curve, i / 59));
  const fitted = fitCurves(points, 0.5);
  assert.equal(fitted.length, 1);
  assert.ok(maxDistance(fitted, points) <= 0.5);
  assert.deepEqual(fitted[0][0], points[0]);
  assert.deepEqual(fitted[0][3], points[59]);
});

test('a sine wave needs several cubics, joined end to start, all within the tolerance', () => {
  const points = Array.from({ length: 200 }, (_, i) => ({ x: i * 2, y: 40 * Math.sin(i / 12) }));
  const fitted = fitCurves(points, 1);
  assert.ok(fitted.length > 1 && fitted.length < 20, `${fitted.length} curves`);
  for (let i = 1; i < fitted.length; i++) assert.deepEqual(fitted[i][0], fitted[i - 1][3]);
  assert.ok(maxDistance(fitted, points) <= 1.05);
});

test('a corner is split and each side fitted; noisy duplicates are dropped', () => {
  const points = [];
  for (let i = 0; i <= 50; i++) points.push({ x: i * 2, y: 0 }, { x: i * 2, y: 0 });
  for (let i = 1; i <= 50; i++) points.push({ x: 100, y: i * 2 });
  const fitted = fitCurves(points, 1);
  assert.ok(fitted.length >= 2);
  assert.ok(maxDistance(fitted, points) <= 1.05);
});

test('fewer than two distinct points fit nothing', () => {
  assert.deepEqual(fitCurves([{ x: 1, y: 1 }, { x: 1, y: 1 }], 1), []);
});
