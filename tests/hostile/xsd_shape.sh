#!/usr/bin/env bash
# The embedded XSD keeps the shape that makes validating hostile input cheap
# on libxml2 2.9.14 (reliability.md §7 E.2, §1.6): no identity constraints
# (xs:key, xs:unique, xs:keyref: their tables grow with the input), no bounded
# maxOccurs above 1 (counted content models), no xs:include, xs:import or
# xs:redefine (nothing to resolve at start-up). Read with xmllint, so that the
# schema's own comments, which name these constructs, do not count.
#
#   xsd_shape.sh XMLLINT SCHEMA.xsd
set -euo pipefail
xmllint=$1 xsd=$2
count() { "$xmllint" --xpath "count($1)" "$xsd"; }
failed=0
for what in key unique keyref include import redefine; do
  n=$(count "//*[local-name()='$what' and namespace-uri()='http://www.w3.org/2001/XMLSchema']")
  [ "$n" = 0 ] || { echo "FAIL: $xsd has $n xs:$what"; failed=1; }
done
n=$(count "//@maxOccurs[. != 'unbounded' and number(.) > 1]")
[ "$n" = 0 ] || { echo "FAIL: $xsd has $n bounded maxOccurs above 1"; failed=1; }
elements=$(count "//*[local-name()='element']")
[ "$elements" -gt 0 ] || { echo "FAIL: no xs:element read from $xsd"; failed=1; }
[ "$failed" -eq 0 ] && echo "xsd shape: $elements element declarations, no identity constraints, no bounded maxOccurs > 1, nothing included"
exit "$failed"
