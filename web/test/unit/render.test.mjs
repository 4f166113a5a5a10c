import { test } from 'node:test';
import assert from 'node:assert/strict';
import { RenderQueue } from '../../src/render.js';

test('one request in flight; the latest pending program wins, the ones in between are dropped', async () => {
  const sent = [], answers = [], resolvers = [];
  const queue = new RenderQueue(
    (program) => { sent.push(program); return new Promise((r) => resolvers.push(() => r({ ok: true, program }))); },
    (result) => answers.push(result.program), () => 0);
  queue.request('a'); queue.request('b'); queue.request('c');
  assert.deepEqual(sent, ['a']);
  resolvers.shift()();
  await new Promise((r) => setTimeout(r, 0));
  assert.deepEqual(sent, ['a', 'c']);
  resolvers.shift()();
  await new Promise((r) => setTimeout(r, 0));
  assert.deepEqual(answers, ['a', 'c']);
  assert.ok(queue.idle());
});

test('a failed fetch is reported as an error result', async () => {
  let got;
  const queue = new RenderQueue(() => Promise.reject(new Error('down')), (r) => { got = r; });
  queue.request('x');
  await new Promise((r) => setTimeout(r, 0));
  assert.equal(got.ok, false);
  assert.equal(got.error.error, 'network');
});
