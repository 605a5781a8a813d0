# A 2 m x 2 m arena fenced by four walls, included by the importer fixtures (like the reference's
# base-walls-min.g, smaller).
world { X:[0 0 .1] }

floor (world){ shape:ssBox, Q:[0 0 -0.05], size:[2 2 .1 .04], contact: 1 }
outwall_s (world){ shape:ssBox, Q:[0 -0.95 0.2], size:[2 .1 0.4 .04], contact: 1 }
outwall_n (world){ shape:ssBox, Q:[0 0.95 0.2], size:[2 .1 0.4 .04], contact: 1 }
outwall_w (world){ shape:ssBox, Q:[-0.95 0 0.2], size:[.1 2 0.4 .04], contact: 1 }
outwall_e (world){ shape:ssBox, Q:[0.95 0 0.2], size:[.1 2 0.4 .04], contact: 1 }
