/** A file name that says OFF: `.off` or `.off.gz`, any case (a drop's choice, an archive's model). */
export const OFF_NAME = /\.off(\.gz)?$/i;
/** An archive's file name: the load takes the first .off file inside (load/unpack.ts). */
export const ARCHIVE_NAME = /\.(zip|tar|tar\.gz|tgz)$/i;

/**
 * Of an archive's files (in its order), the first `.off` file and how many it holds; macOS's
 * `__MACOSX/` copies and `._` files are not models. Without one, an Error that lists what the
 * archive holds.
 */
export function firstModel<E extends { name: string }>(kind: string, entries: E[]): { entry: E; offFiles: number } {
  const models = entries.filter((e) => OFF_NAME.test(e.name) && !/(^|\/)__MACOSX\//.test(e.name) && !/(^|\/)\._/.test(e.name));
  if (models.length === 0) {
    const list = entries.slice(0, 5).map((e) => e.name).join(', ');
    throw new Error(`the ${kind} archive holds no .off file (${entries.length === 0 ? 'it holds no file' : `it holds ${list}${entries.length > 5 ? `, and ${entries.length - 5} more` : ''}`})`);
  }
  return { entry: models[0], offFiles: models.length };
}
