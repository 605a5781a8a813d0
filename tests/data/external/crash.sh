#!/bin/sh
# Hostile: dies by SIGSEGV after saying something.
echo "about to crash" >&2
kill -SEGV $$
