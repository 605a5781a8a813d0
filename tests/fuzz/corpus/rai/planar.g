# planar (Planar, with-obstacle), written by segman_bench export-rai
world {}
floor (world) { shape:ssBox, Q:[0 0 -0.05], size:[2 2 0.1 0], contact:1 }
wall_a (world) { shape:ssBox, Q:[0 0.5 0.1 0.9689124217106447 0 0 0.24740395925452294], size:[0.6 0.1 0.2 0.02], contact:1 }
wall_b (world) { shape:ssBox, Q:[0.95 0 0.1], size:[0.1 2 0.2 0], contact:1 }
pillar (world) { shape:cylinder, Q:[-0.6 0.75 0.1], size:[0.2 0.1], contact:1 }
wedge (world) { shape:ssCvx, Q:[0.5 0.8 0.1 0.992197667229329 0 0 -0.12467473338522769], core:[-0.1 -0.05 0 0.15 -0.05 0 0 0.1 0], size:[0.01], contact:1 }
ego (world) { shape:cylinder, Q:[-0.5 -0.5 0.1], size:[0.2 0.15], joint:transXY, contact:1, logical:{gripper} }
obj (world) { shape:ssCvx, Q:[0.5 -0.5 0.1], core:[-0.1 -0.08 0 0.1 -0.08 0 0 0.1 0], size:[0], contact:1, joint:rigid, logical:{movable_go} }
obj1 (world) { shape:ssBox, Q:[-0.5 0.3 0.1], size:[0.1 0.4 0.2 0.02], contact:1, joint:rigid, logical:{movable_o} }
obj1_s1 (obj1) { shape:ssBox, Q:[0.15 0.15 0 0.9887710779360422 0 0 0.14943813247359922], size:[0.2 0.1 0.2 0.05], contact:1 }
puck (world) { shape:cylinder, Q:[0 -0.7 0.1], size:[0.2 0.08], contact:1, joint:rigid }
goal (world) { shape:box, Q:[0.5 0.5 0 0.9238795325112867 0 0 0.3826834323650898], size:[0.2 0.2 0.01], contact:0, logical:{goal} }
