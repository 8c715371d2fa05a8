import { describe, expect, it } from 'vitest';
import { chooseDrop } from '../../src/ui/drop';

describe('what a drop on the page loads (chooseDrop)', () => {
  it('a file: the first named OFF (.off, .off.gz, any case), else the first archive, else the first, so that its error names its format', () => {
    expect(chooseDrop(['bunny.off'], '', '')).toEqual({ file: 0, of: 1 });
    expect(chooseDrop(['readme.txt', 'model.mtl', 'Bunny.OFF', 'cow.off'], '', '')).toEqual({ file: 2, of: 4 });
    expect(chooseDrop(['scan.ply', 'big.off.gz'], '', '')).toEqual({ file: 1, of: 2 });
    expect(chooseDrop(['scan.ply', 'scan.stl'], '', '')).toEqual({ file: 0, of: 2 });
    // no OFF file: the first archive (the load takes the first .off inside it)
    expect(chooseDrop(['readme.txt', 'models.ZIP', 'other.zip'], '', '')).toEqual({ file: 1, of: 3 });
    expect(chooseDrop(['readme.txt', 'tp4.tar.gz'], '', '')).toEqual({ file: 1, of: 2 });
    expect(chooseDrop(['notes.gz', 'tp4.tgz', 'tp4.tar'], '', '')).toEqual({ file: 1, of: 3 });
    expect(chooseDrop(['models.zip', 'cow.off'], '', '')).toEqual({ file: 1, of: 2 });
    // files win over the text a file manager adds beside them
    expect(chooseDrop(['a.off'], 'file:///home/a.off', '/home/a.off')).toEqual({ file: 0, of: 1 });
  });

  it('no file: a dragged link, from text/uri-list (comments skipped) or plain text, if it is one http(s) URL', () => {
    expect(chooseDrop([], '# dragged from a course page\r\nhttps://example.org/models/cow.off\r\n', 'https://example.org/models/cow.off')).toEqual({ url: 'https://example.org/models/cow.off' });
    expect(chooseDrop([], '', '  http://127.0.0.1:4173/models/sphere.off \n')).toEqual({ url: 'http://127.0.0.1:4173/models/sphere.off' });
    expect(chooseDrop([], 'https://example.org/a b.off', '')).toBeNull(); // not one URL
    expect(chooseDrop([], '', 'a sentence, not a link')).toBeNull();
    expect(chooseDrop([], 'javascript:alert(1)', '')).toBeNull();
    expect(chooseDrop([], 'file:///home/me/cow.off', '')).toBeNull(); // a page cannot read it: drop the file itself
    expect(chooseDrop([], '', '')).toBeNull();
  });
});
