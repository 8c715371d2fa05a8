/**
 * A single-pass byte scanner for ASCII OFF: tokens are offsets into the buffer, numbers are parsed
 * straight from the bytes (no string per token), comments run from `#` to the end of the line and
 * `\r`, `\n` and `\r\n` all end a line.
 */

const NL = 10;
const CR = 13;
const HASH = 35;

/** Powers of ten that are exact doubles: a mantissa below 2^53 divided by one of them rounds correctly. */
export const POW10 = new Float64Array(23);
for (let i = 0, p = 1; i < 23; i++, p *= 10) POW10[i] = p;

export function isSpace(c: number): boolean {
  // space, \t, \v, \f; \n and \r are handled apart because they count lines
  return c === 32 || c === 9 || c === 11 || c === 12;
}

/**
 * What ends a token: whitespace, a line break or a comment. Any other byte is part of it, a control
 * byte (NUL, Ctrl-Z) too: then the token is not a number, and its message shows the byte (see
 * shownToken), where a token ended by it was empty and the scan stood still on it.
 */
function endsToken(c: number): boolean {
  return isSpace(c) || c === NL || c === CR || c === HASH;
}

const UTF8 = new TextDecoder('utf-8', { fatal: true });

export class Scanner {
  readonly bytes: Uint8Array;
  pos: number;
  /** 1-based line of `pos`. */
  line = 1;
  /** Byte offset where the current line starts (for columns). */
  lineStart = 0;
  /** The last token read: its byte range and line. */
  tokStart = 0;
  tokEnd = 0;
  tokLine = 1;
  tokColumn = 1;
  /** Set by readNumber: the token had a '.', or an exponent (it was written as a float). */
  tokIsFloat = false;

  constructor(bytes: Uint8Array, start = 0) {
    this.bytes = bytes;
    this.pos = start;
  }

  /** Skips whitespace, line breaks and comments; true when a token starts at `pos`. */
  skip(): boolean {
    const b = this.bytes;
    const n = b.length;
    let p = this.pos;
    while (p < n) {
      const c = b[p];
      if (isSpace(c)) p++;
      else if (c === NL) {
        p++;
        this.line++;
        this.lineStart = p;
      } else if (c === CR) {
        p++;
        if (p < n && b[p] === NL) p++;
        this.line++;
        this.lineStart = p;
      } else if (c === HASH) {
        while (p < n && b[p] !== NL && b[p] !== CR) p++;
      } else break;
    }
    this.pos = p;
    return p < n;
  }

  /** The last line that holds anything, for "unexpected end of file" messages. */
  eofLine(): number {
    return this.lineStart === this.bytes.length && this.line > 1 ? this.line - 1 : this.line;
  }

  /** Skips spaces and tabs only; true when another token follows on the same line. */
  skipInline(): boolean {
    const b = this.bytes;
    const n = b.length;
    let p = this.pos;
    while (p < n && isSpace(b[p])) p++;
    this.pos = p;
    if (p >= n) return false;
    const c = b[p];
    return c !== NL && c !== CR && c !== HASH;
  }

  /** Marks the token at `pos` (after skip) and moves past it. */
  private mark(): void {
    const b = this.bytes;
    const n = b.length;
    let p = this.pos;
    this.tokStart = p;
    this.tokLine = this.line;
    this.tokColumn = p - this.lineStart + 1;
    while (p < n && !endsToken(b[p])) p++;
    this.tokEnd = p;
    this.pos = p;
  }

  /** The next token as a string (header keywords, error messages); null at end of file. */
  readWord(): string | null {
    if (!this.skip()) return null;
    this.mark();
    return this.tokenText();
  }

  /**
   * The last token as a message shows it: its text read as UTF-8, with control bytes written as
   * `\x00` (invisible, or ending the message, otherwise) and a no-break space as `\u00a0`.
   */
  shownToken(): string {
    const end = Math.min(this.tokEnd, this.tokStart + 40);
    const bytes = this.bytes.subarray(this.tokStart, end);
    let text: string;
    try {
      text = UTF8.decode(bytes);
    } catch {
      // not UTF-8 (binary, or cut inside a character at 40 bytes): the bytes beyond ASCII as \x..
      text = String.fromCharCode(...bytes).replace(/[\x80-\xff]/g, (c) => `\\x${c.charCodeAt(0).toString(16)}`);
    }
    const shown = text.replace(/[\x00-\x1f\x7f-\x9f\u00a0]/g, (c) => (c === '\u00a0' ? '\\u00a0' : `\\x${c.charCodeAt(0).toString(16).padStart(2, '0')}`));
    return end < this.tokEnd ? shown + '…' : shown;
  }

  tokenText(): string {
    let s = '';
    const end = Math.min(this.tokEnd, this.tokStart + 40);
    for (let i = this.tokStart; i < end; i++) s += String.fromCharCode(this.bytes[i]);
    return end < this.tokEnd ? s + '…' : s;
  }

  /**
   * Reads the next token as a number, from the bytes. Returns NaN when the token is not a number
   * (the caller reports it with tokenText()); `nan` and `inf` come back as NaN/±Infinity with
   * tokIsFloat set, so the caller can tell them apart with isNanInfToken().
   * Call skip() first; the token is consumed either way.
   */
  readNumber(): number {
    // One pass: the digits are read as the token is found; only a token that does not end where
    // its number does (garbage, nan/inf) is scanned again, by mark(), for the slow path.
    const b = this.bytes;
    const end = b.length;
    let p = this.pos;
    this.tokStart = p;
    this.tokLine = this.line;
    this.tokColumn = p - this.lineStart + 1;
    this.tokIsFloat = false;
    let neg = false;
    if (b[p] === 45 /* - */) {
      neg = true;
      p++;
    } else if (b[p] === 43 /* + */) p++;
    let mant = 0;
    let digits = 0; // significant digits in mant
    let scale = 0; // decimal exponent correction
    let any = false;
    let isFloat = false;
    while (p < end) {
      const d = b[p] - 48;
      if (d < 0 || d > 9) break;
      any = true;
      if (digits < 17) {
        mant = mant * 10 + d;
        if (mant !== 0) digits++;
      } else scale++;
      p++;
    }
    if (p < end && b[p] === 46 /* . */) {
      isFloat = true;
      p++;
      while (p < end) {
        const d = b[p] - 48;
        if (d < 0 || d > 9) break;
        any = true;
        if (digits < 17) {
          mant = mant * 10 + d;
          if (mant !== 0) digits++;
          scale--;
        }
        p++;
      }
    }
    if (!any) return this.slow(true, neg);
    if (p < end && (b[p] === 101 || b[p] === 69) /* e E */) {
      isFloat = true;
      p++;
      let eneg = false;
      if (b[p] === 45) {
        eneg = true;
        p++;
      } else if (b[p] === 43) p++;
      let e = 0;
      let edigits = 0;
      while (p < end) {
        const d = b[p] - 48;
        if (d < 0 || d > 9) break;
        e = e * 10 + d;
        edigits++;
        p++;
      }
      if (edigits === 0) return this.slow(false, neg);
      scale += eneg ? -e : e;
    }
    if (p < end) {
      // the token goes on: not a number (above a space only '#' ends it)
      const c = b[p];
      if (c > 32 ? c !== HASH : !endsToken(c)) return this.slow(false, neg);
    }
    this.tokEnd = p;
    this.pos = p;
    this.tokIsFloat = isFloat;
    let v: number;
    if (digits <= 15 && scale >= -22 && scale <= 22) {
      v = scale < 0 ? mant / POW10[-scale] : mant * POW10[scale];
    } else {
      // rare: many digits or a large exponent; let the platform round it correctly
      v = parseFloat(this.tokenText());
      return v; // parseFloat keeps the sign
    }
    return neg ? -v : v;
  }

  /** The token is not a plain number: consumed whole, and NaN unless it is a nan/inf word. */
  private slow(noDigits: boolean, neg: boolean): number {
    this.pos = this.tokStart;
    this.mark();
    this.tokIsFloat = false;
    return noDigits ? this.special(neg) : NaN;
  }

  /** `nan`, `inf`, `infinity` in any case, optionally signed. */
  private special(neg: boolean): number {
    const t = this.tokenText().toLowerCase().replace(/^[+-]/, '');
    this.tokIsFloat = true;
    if (t === 'nan') return NaN;
    if (t === 'inf' || t === 'infinity') return neg ? -Infinity : Infinity;
    this.tokIsFloat = false;
    return NaN;
  }

  /** True when the last readNumber() token was a written nan/inf (not garbage). */
  isNanInfToken(): boolean {
    return this.tokIsFloat;
  }

  /**
   * Reads the numbers left on the current line (up to a comment or line break) into `out`;
   * returns how many there were (it keeps counting past out.length), or -1 when one is not a number.
   * `floatSeen` is set when any of them was written as a float.
   */
  readLine(out: Float64Array): number {
    let count = 0;
    this.lineFloat = false;
    while (this.skipInline()) {
      const v = this.readNumber();
      if (Number.isNaN(v) && !this.isNanInfToken()) return -1;
      if (this.tokIsFloat) this.lineFloat = true;
      if (count < out.length) out[count] = v;
      count++;
    }
    return count;
  }
  lineFloat = false;
}
