# Include bomb, level 2: ten copies of the next level (the last is empty).
Include: <rai-bomb-3.g>
Include: <rai-bomb-3.g>
Include: <rai-bomb-3.g>
Include: <rai-bomb-3.g>
Include: <rai-bomb-3.g>
Include: <rai-bomb-3.g>
Include: <rai-bomb-3.g>
Include: <rai-bomb-3.g>
Include: <rai-bomb-3.g>
Include: <rai-bomb-3.g>
