// The program in a CodeMirror 6 editor: PostScript highlighting, an error shown at its line
// (a lint diagnostic and a line class), and replacing the text with a minimal change so the
// cursor and scroll position survive regeneration from the drawing.

import { EditorView, basicSetup } from 'codemirror';
import { StateEffect, StateField } from '@codemirror/state';
import { Decoration } from '@codemirror/view';
import { StreamLanguage } from '@codemirror/language';
import { setDiagnostics, lintGutter } from '@codemirror/lint';

const postscript = StreamLanguage.define({
  name: 'postscript',
  token(stream) {
    if (stream.eatSpace()) return null;
    if (stream.match('%%')) { stream.skipToEnd(); return 'meta'; }
    if (stream.eat('%')) { stream.skipToEnd(); return 'comment'; }
    if (stream.eat('(')) {
      let depth = 1;
      while (depth > 0 && !stream.eol()) {
        const c = stream.next();
        if (c === '\\') stream.next(); else if (c === '(') depth++; else if (c === ')') depth--;
      }
      return 'string';
    }
    if (stream.match(/^[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?(?=[\s[\]{}()/%<>]|$)/)) return 'number';
    if (stream.match(/^\/[^\s[\]{}()/%<>]*/)) return 'atom';
    if (stream.match(/^(<<|>>|[[\]{}])/)) return 'bracket';
    if (stream.match(/^[^\s[\]{}()/%<>]+/)) return 'keyword';
    stream.next();
    return null;
  },
});

const setErrorLine = StateEffect.define();
const errorLineField = StateField.define({
  create: () => Decoration.none,
  update(decorations, tr) {
    decorations = decorations.map(tr.changes);
    for (const e of tr.effects) {
      if (e.is(setErrorLine)) {
        decorations = e.value == null ? Decoration.none
          : Decoration.set([Decoration.line({ class: 'cm-sinew-error-line' }).range(e.value)]);
      }
    }
    return decorations;
  },
  provide: (f) => EditorView.decorations.from(f),
});

export class CodeEditor {
  constructor(parent, onUserEdit) {
    this.view = new EditorView({
      parent,
      extensions: [
        basicSetup, postscript, lintGutter(), errorLineField,
        EditorView.updateListener.of((u) => {
          if (u.docChanged && u.transactions.some((t) => t.isUserEvent('input') || t.isUserEvent('delete') ||
            t.isUserEvent('undo') || t.isUserEvent('redo') || t.isUserEvent('move'))) onUserEdit(this.text());
        }),
      ],
    });
  }

  text() { return this.view.state.doc.toString(); }

  // Replaces the text by changing only the part between the common prefix and suffix.
  setText(text) {
    const old = this.text();
    if (old === text) return;
    let start = 0;
    while (start < old.length && start < text.length && old[start] === text[start]) start++;
    let endOld = old.length, endNew = text.length;
    while (endOld > start && endNew > start && old[endOld - 1] === text[endNew - 1]) { endOld--; endNew--; }
    this.view.dispatch({ changes: { from: start, to: endOld, insert: text.slice(start, endNew) } });
  }

  // Shows `message` at 1-based `line`, or clears the error (line null).
  showError(line, message) {
    const { state } = this.view;
    if (line == null || line < 1 || line > state.doc.lines) {
      this.view.dispatch(setDiagnostics(state, []), { effects: setErrorLine.of(null) });
      return;
    }
    const l = state.doc.line(line);
    this.view.dispatch(setDiagnostics(state, [{ from: l.from, to: l.to, severity: 'error', message, source: 'sinew' }]),
      { effects: setErrorLine.of(l.from) });
  }
}
