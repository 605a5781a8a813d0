# Include bomb, level 0: ten copies of the next level (the last is empty).
Include: <rai-bomb-1.g>
Include: <rai-bomb-1.g>
Include: <rai-bomb-1.g>
Include: <rai-bomb-1.g>
Include: <rai-bomb-1.g>
Include: <rai-bomb-1.g>
Include: <rai-bomb-1.g>
Include: <rai-bomb-1.g>
Include: <rai-bomb-1.g>
Include: <rai-bomb-1.g>
