// Renders programs on the server, one request at a time: while one is in flight, newer
// programs replace each other in a single pending slot, and the pending one goes out when the
// answer comes back. So the latest program always wins, a stale answer never overwrites a
// newer one, and a fast slider does not queue up renders on the server.

export class RenderQueue {
  // fetchFn(program, options) -> Promise of {ok: true, blob} or {ok: false, error}; onResult
  // receives (result, job) for every answer, in order; job.requestedAt is when it was asked for.
  constructor(fetchFn, onResult, now = () => performance.now()) {
    this.fetchFn = fetchFn;
    this.onResult = onResult;
    this.now = now;
    this.inFlight = null;
    this.pending = null;
    this.sequence = 0;
  }

  request(program, options = {}) {
    const job = { program, options, sequence: ++this.sequence, requestedAt: this.now() };
    if (this.inFlight) {
      // The replaced job keeps its earliest request time, so latency counts from the first input.
      if (this.pending) job.requestedAt = Math.min(job.requestedAt, this.pending.requestedAt);
      this.pending = job;
    } else {
      this.start(job);
    }
    return job.sequence;
  }

  async start(job) {
    this.inFlight = job;
    job.sentAt = this.now();
    let result;
    try {
      result = await this.fetchFn(job.program, job.options);
    } catch (e) {
      result = { ok: false, error: { error: 'network', command: String(e.message || e) } };
    }
    job.answeredAt = this.now();
    this.inFlight = null;
    const next = this.pending;
    this.pending = null;
    if (next) this.start(next);
    result.stale = Boolean(next);
    this.onResult(result, job);
  }

  idle() { return !this.inFlight && !this.pending; }
}

// The server's render endpoint: 200 and the page, or 422 and the PostScript error as JSON.
export async function renderOnServer(program, { format = 'png', dpi = 72, page = 1, draft = false, signal } = {}) {
  const response = await fetch(`/api/render?format=${format}&dpi=${dpi}&page=${page}${draft ? '&draft=1' : ''}`, {
    method: 'POST', body: program, headers: { 'Content-Type': 'application/postscript' }, signal,
  });
  if (response.ok) return { ok: true, blob: await response.blob() };
  let error;
  try { error = await response.json(); } catch { error = { error: `HTTP ${response.status}` }; }
  return { ok: false, error, status: response.status };
}
