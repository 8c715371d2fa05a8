import { ARCHIVE_NAME, OFF_NAME } from '../load/archive-entry';

/**
 * What a drop on the page loads. Files: the first whose name says OFF (`.off`, `.off.gz`, any
 * case), else the first archive (.zip, .tar, .tar.gz, .tgz), else the first (so that a PLY or an
 * STL gets its own error, which names the format).
 * No file: a link dragged from another page (a course page's link to a model) is loaded as the
 * `model` URL, as `#model=` would; text that is not a single http(s) URL is not.
 */
export type DropChoice = { file: number; of: number } | { url: string } | null;

export function chooseDrop(fileNames: readonly string[], uriList: string, text: string): DropChoice {
  if (fileNames.length > 0) {
    const off = fileNames.findIndex((n) => OFF_NAME.test(n));
    const archive = fileNames.findIndex((n) => ARCHIVE_NAME.test(n));
    return { file: off >= 0 ? off : Math.max(0, archive), of: fileNames.length };
  }
  // text/uri-list: one URL a line, lines starting with # are comments (RFC 2483)
  const uris = uriList.split(/\r?\n/).map((l) => l.trim()).filter((l) => l && !l.startsWith('#'));
  const candidate = uris[0] ?? text.trim();
  if (!/^https?:\/\/\S+$/i.test(candidate)) return null;
  try {
    return { url: new URL(candidate).href };
  } catch {
    return null;
  }
}
