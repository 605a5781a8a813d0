# Included by ../syntax.g with single quotes, the path relative to the including file.
# X is absolute: the block lands at (0.7, 0.1) although its parent is shifted by 0.1 in x.
extra_block (world_offset) { shape:ssBox, X:[0.7 0.1 0.3], size:[0.1 0.1 0.1 0.01], contact:1 }
