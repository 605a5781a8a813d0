# A 2 m x 2 m arena fenced by four walls, included by the importer fixtures (like the reference's
# base-walls-min.g, smaller).
world { X:[0 0 .1] }

floor (world){ shape:ssBox, Q:[0 0 -0.05], size:[2 2 .1 .04], contact: 1 }
outwall_s (world){ shape:ssBox, Q:[0 -0.95 0.2], size:[2 .1 0.4 .04], contact: 1 }
outwall_n (world){ shape:ssBox, Q:[0 0.95 0.2], size:[2 .1 0.4 .04], contact: 1 }
outwall_w (world){ shape:ssBox, Q:[-0.95 0 0.2], size:[.1 2 0.4 .04], contact: 1 }
outwall_e (world){ shape:ssBox, Q:[0.95 0 0.2], size:[.1 2 0.4 .04], contact: 1 }
# Importer fixture: every construct the reference scenes use, once. The expected scene is worked
# out by hand in tests/scene/test_rai_import.cpp (world x, y of each frame in the comments).

world_offset (world) { Q:"t(0.1 0 0)" }   # no shape: not geometry, but moves its children

wall_t (world_offset) { shape:ssBox, Q:"t(0.2 0.5 0.3)", size:[0.6 .1 0.6 .02], contact: 1 }  # (0.3, 0.5)
wall_box (world) { type:box size=[0.1 0.3 0.2], Q:<t(-0.5 0.5 0.1)> contact:1 }                # box: r = 0
wall_turned (world) { shape:ssBox, Q:"t(0.75 0.5 0.1) d(90 0 0 1)", size:[0.4 0.1 0.2 0.02], contact:1 }  # 0.1 x 0.4
pillar (world) { shape:ssCylinder, Q:[0 -0.6 0.1, -1, 0, 0, 0], size:[0.2 0.05 0.01], contact:1 }  # disc r 0.05
decoration (world) { shape:ssBox, Q:"t(0 0 0.5)", size:[0.2 0.2 0.1 0.01], contact:0 }       # not a wall
marker_cam(world): { X: [0 0.6, 2.1, 0.00040292, -0.99999992, 0, 0], shape: marker, size: [0.1] },

egoJoint(world){ Q:[0 0 0.1] } # the agent's joint frame
ego(egoJoint) {
    shape:ssCylinder, Q:[-0.5 -0.5 0], size:[.2 .12 .02], logical:{gripper}, limits: [-4 4 -4 4],
    joint:transXY, contact: 1
}

objJoint(world){ Q:[0.0 0.0 0.1] }
obj(objJoint) { type:ssBox size:[.2 .2 .2 .02] Q:"t(0.5 -0.5  0)" logical={ object }, joint:rigid, contact: 1 }

lockJoint (world) { Q:[0 0 0.1] }
lock (lockJoint) { shape:ssBox, Q:[-0.4 0.0 0], size:[.1 .4 .2 .02], joint:rigid friction:.1  contact: 1 }
lock_arm (lock) { shape:ssBox, Q:[.15 .15 0], size:[.2 .1 .2 .02] contact: 1 }    # part of lock
lock_paint (lock) { shape:ssBox, Q:[0 0 0.1], size:[.1 .1 .01 .005] }            # no contact: no part

# Rotated by -90 degrees about z: extents swap, the tip's offset (0.2, 0) turns to (0, -0.2).
turned_body (world) { X:"t(0.2 -0.2 0.1) d(-90 0 0 1)", joint:rigid, shape:box, size:[0.3 0.1 0.1], contact:1 }
turned_tip (turned_body) { shape:box, Q:[0.2 0 0], size:[0.1 0.05 0.1], contact:1 }

goal (floor) { shape:ssBox, Q:"t(-0.75 0 0)", size:[0.2 0.2 .1 .005], contact:0 }              # (-0.75, 0)
camera_gl(world){ Q:"t(0 0 16) d(180 1 0 0)" shape:camera width:900 height:900}

