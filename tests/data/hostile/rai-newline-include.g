Include: 'no
such.g'
