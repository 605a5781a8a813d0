# Include bomb, level 4: ten copies of the next level (the last is empty).
