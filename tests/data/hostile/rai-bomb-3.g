# Include bomb, level 3: ten copies of the next level (the last is empty).
Include: <rai-bomb-4.g>
Include: <rai-bomb-4.g>
Include: <rai-bomb-4.g>
Include: <rai-bomb-4.g>
Include: <rai-bomb-4.g>
Include: <rai-bomb-4.g>
Include: <rai-bomb-4.g>
Include: <rai-bomb-4.g>
Include: <rai-bomb-4.g>
Include: <rai-bomb-4.g>
