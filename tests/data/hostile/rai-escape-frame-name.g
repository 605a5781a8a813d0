Include: <rai-base.g>
ego (world){ shape:ssCylinder, Q:[-0.5 -0.5 0], size:[.2 .1 .02], joint:transXY, contact: 1 }
goal (floor){ shape:ssBox, Q:[0.5 0.5 0], size:[.2 .2 .1 .005], contact: 0 }
objJoint (world){ Q:[0.5 -0.5 0.1] }
obj (objJoint){ shape:ssBox, size:[.2 .2 .2 .02], joint:rigid, contact: 1 }
block (world){ shape:ssBox, Q:[0 0.5 0.1], size:[.2 .2 .2 .02], contact: 1 }
