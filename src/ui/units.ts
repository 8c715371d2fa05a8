/** A file's size as people read it: `220.9 KiB`, `35.0 MiB` (binary units, as file managers on Linux and Windows show them). */
export function sizeText(bytes: number): string {
  if (bytes < 1024) return `${bytes} B`;
  if (bytes < 1024 * 1023.95) return `${(bytes / 1024).toFixed(1)} KiB`; // (not "1024.0 KiB")
  return `${(bytes / (1024 * 1024)).toFixed(1)} MiB`;
}

/** A duration: milliseconds up to 10 s (`467 ms`), then seconds (`13.2 s`). */
export function durationText(ms: number): string {
  return ms < 10000 ? `${ms.toFixed(0)} ms` : `${(ms / 1000).toFixed(1)} s`;
}

/**
 * A count with its thousands grouped, as English writes it: `6,966`, `1,003,520`. Not
 * `toLocaleString`: its first call loads the number formats of the browser's locale data, a
 * task of 60–90 ms under a software GPU's load, in the task that shows a viewer's first frame.
 */
export function countText(n: number): string {
  return String(Math.round(n)).replace(/\B(?=(\d{3})+(?!\d))/g, ',');
}
