#!/usr/bin/env python3
"""Makes user-like point labels for data/drawings/charN (JSON form of README "Formats").

A user labels a drawing by clicking on its ink and on the paper around it. This script plays
that user once, deterministically: character points are ink pixels (clearly darker than the
paper) inside the true silhouette; background points are paper pixels at least 12 px outside
it. The interior paper is not labelled: colour alone cannot tell it from the background, hole
filling must (de Juan & Bodenheimer Sec. 3). Needs oiiotool (Debian: openimageio-tools).

    python3 scripts/make_drawing_labels.py data/drawings/char1 [...]
"""
import json, os, random, subprocess, sys, tempfile


def read_pnm(path):
    with open(path, 'rb') as f:
        data = f.read()
    fields, pos = [], 0
    while len(fields) < 4:
        while data[pos:pos + 1].isspace():
            pos += 1
        if data[pos:pos + 1] == b'#':
            pos = data.index(b'\n', pos)
            continue
        end = pos
        while not data[end:end + 1].isspace():
            end += 1
        fields.append(data[pos:end])
        pos = end
    channels = 3 if fields[0] == b'P6' else 1
    w, h = int(fields[1]), int(fields[2])
    return w, h, channels, data[pos + 1:]


def convert(src, dst, channels):
    subprocess.run(['oiiotool', src, '--ch', channels, '-d', 'uint8', '-o', dst], check=True)


def main(folder, per_class=60, margin=12):
    with tempfile.TemporaryDirectory() as tmp:
        convert(os.path.join(folder, 'image.png'), os.path.join(tmp, 'i.ppm'), 'R,G,B')
        convert(os.path.join(folder, 'mask.png'), os.path.join(tmp, 'm.pgm'), '0')
        w, h, _, rgb = read_pnm(os.path.join(tmp, 'i.ppm'))
        _, _, _, mask = read_pnm(os.path.join(tmp, 'm.pgm'))
    lum = [(rgb[3 * i] * 299 + rgb[3 * i + 1] * 587 + rgb[3 * i + 2] * 114) // 1000 for i in range(w * h)]
    inside = [mask[i] > 127 for i in range(w * h)]
    # Distance (chessboard) to the silhouette, capped at margin: two sweeps.
    far = [0 if inside[i] else margin for i in range(w * h)]
    for sweep in (range(h), range(h - 1, -1, -1)):
        for y in sweep:
            xs = range(w) if sweep.start == 0 else range(w - 1, -1, -1)
            for x in xs:
                i = y * w + x
                for dy in (-1, 0, 1):
                    for dx in (-1, 0, 1):
                        yy, xx = y + dy, x + dx
                        if 0 <= yy < h and 0 <= xx < w:
                            far[i] = min(far[i], far[yy * w + xx] + 1)
    paper = sorted(lum[i] for i in range(w * h) if far[i] >= margin)
    paper_level = paper[len(paper) // 2]
    ink = [i for i in range(w * h) if inside[i] and lum[i] < 0.6 * paper_level]
    background = [i for i in range(w * h) if far[i] >= margin]
    rng = random.Random(1)
    pick = lambda pool: sorted(rng.sample(pool, min(per_class, len(pool))))
    doc = {'frame': 'image.png',
           'character': [[i % w, i // w] for i in pick(ink)],
           'background': [[i % w, i // w] for i in pick(background)],
           'note': 'made by scripts/make_drawing_labels.py: ink inside the true silhouette, paper >= %d px outside' % margin}
    with open(os.path.join(folder, 'labels.json'), 'w') as f:
        json.dump(doc, f)
        f.write('\n')
    print(folder, 'paper level', paper_level, 'ink pixels', len(ink), '->', len(doc['character']), '+', len(doc['background']))


if __name__ == '__main__':
    for folder in sys.argv[1:]:
        main(folder)
