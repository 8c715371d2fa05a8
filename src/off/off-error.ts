/** A malformed OFF file: `line` is 1-based, `column` 1-based (0 when unknown). */
export class OffParseError extends Error {
  readonly line: number;
  readonly column: number;
  /** The message without the "line N:" prefix. */
  readonly detail: string;
  constructor(line: number, detail: string, column = 0) {
    super(`line ${line}: ${detail}`);
    this.name = 'OffParseError';
    this.line = line;
    this.column = column;
    this.detail = detail;
  }
}
