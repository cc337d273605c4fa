# expect: :5:1: error: a tab character in the indentation
# A tab where YAML wants spaces: named as a tab, not as "illegal map value".
name: tabbed
time:
	mode: static
