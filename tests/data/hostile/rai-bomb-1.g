# Include bomb, level 1: ten copies of the next level (the last is empty).
Include: <rai-bomb-2.g>
Include: <rai-bomb-2.g>
Include: <rai-bomb-2.g>
Include: <rai-bomb-2.g>
Include: <rai-bomb-2.g>
Include: <rai-bomb-2.g>
Include: <rai-bomb-2.g>
Include: <rai-bomb-2.g>
Include: <rai-bomb-2.g>
Include: <rai-bomb-2.g>
