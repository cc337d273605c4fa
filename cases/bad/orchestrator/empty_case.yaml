# expect: error: the case file is empty
# Only comments: an empty case, said so.
