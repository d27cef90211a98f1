#!/usr/bin/env python3
"""Writes a synthetic MAPF-style warehouse map in Moving AI's .map format.

The layout follows the idea of Moving AI's MAPF benchmark warehouse maps
(e.g. warehouse-10-20-10-2-1, 161 x 63): rows of shelf blocks with aisles
between them and open floor at both ends, where a robot picks and drops.
It is synthetic, drawn by the rule below; it is NOT that file, and no cell
of it was copied from one.

Rule (defaults: 161 wide, 63 high):
  - shelf blocks of 10 x 2 cells (10 along x, 2 along y), blocked;
  - 11 blocks a row with aisles of 2 free columns between them, centred in x
    with at least 10 free columns of floor at each end;
  - 20 rows of blocks with aisles of 1 free row between them, centred in y
    (2 free rows above and below);
  - every other cell free; the grid's edge is the only wall.
Every free cell is reachable from every other (the aisles join the floor).

Usage: warehouse_map.py [OUT.map]   (default: stdout)
The committed map, scenarios/maps/warehouse-synthetic-161x63.map, is
`tools/experiments/warehouse_map.py scenarios/maps/warehouse-synthetic-161x63.map`.
"""
import sys

WIDTH, HEIGHT = 161, 63
BLOCK_W, BLOCK_H = 10, 2
AISLE_X, AISLE_Y = 2, 1
BLOCKS_X, BLOCKS_Y = 11, 20


def warehouse():
    span_x = BLOCKS_X * BLOCK_W + (BLOCKS_X - 1) * AISLE_X
    span_y = BLOCKS_Y * BLOCK_H + (BLOCKS_Y - 1) * AISLE_Y
    x0, y0 = (WIDTH - span_x) // 2, (HEIGHT - span_y) // 2
    rows = [["."] * WIDTH for _ in range(HEIGHT)]
    for by in range(BLOCKS_Y):
        for bx in range(BLOCKS_X):
            left = x0 + bx * (BLOCK_W + AISLE_X)
            top = y0 + by * (BLOCK_H + AISLE_Y)
            for y in range(top, top + BLOCK_H):
                for x in range(left, left + BLOCK_W):
                    rows[y][x] = "@"
    return rows


def main():
    rows = warehouse()
    text = "type octile\nheight {}\nwidth {}\nmap\n".format(HEIGHT, WIDTH)
    text += "".join("".join(r) + "\n" for r in rows)
    if len(sys.argv) > 1:
        with open(sys.argv[1], "w") as f:
            f.write(text)
    else:
        sys.stdout.write(text)


if __name__ == "__main__":
    main()
