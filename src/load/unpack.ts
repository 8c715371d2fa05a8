import { packedKind } from '../off/packed';
import { gunzip } from './gunzip';
import { unzipOff } from './unzip';
import { untarOff } from './untar';

/** How many layers are unpacked: a .tar.gz holding an .off.gz is three. */
const LAYERS = 3;

/**
 * The bytes the parse reads: a gzip file decompressed; the first `.off` file of a ZIP or tar
 * archive taken out; layer after layer (`models.tar.gz`, an `.off.gz` in a `.zip`); any other bytes
 * as they are. `notes` says which file of an archive holding several was taken (a parse warning).
 * Both load sites, the page's and the worker's, call it before the parse; errors are Errors with
 * plain messages.
 */
export async function unpack(bytes: ArrayBuffer): Promise<{ bytes: ArrayBuffer; notes: string[] }> {
  const notes: string[] = [];
  for (let layer = 0; layer < LAYERS; layer++) {
    const b = new Uint8Array(bytes);
    const kind = packedKind(b);
    if (!kind) break;
    if (kind === 'gzip') {
      bytes = await gunzip(b);
      continue;
    }
    const inner = kind === 'ZIP' ? await unzipOff(b) : untarOff(b);
    bytes = inner.bytes;
    if (inner.offFiles > 1) notes.push(`the ${kind} archive holds ${inner.offFiles} .off files: showing the first, ${inner.name}`);
  }
  return { bytes, notes };
}
