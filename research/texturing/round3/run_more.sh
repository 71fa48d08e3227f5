#!/bin/sh
# second batch: tie-case variants (EDGE_FAST: scale 1 only), then more data for the weak variants
cd "$(dirname "$0")"
for v in ge0 special_round no_special nearest_floor nearest_trunc; do
  echo "$v edge: $(EDGE_FAST=1 /usr/bin/python3 run_mipedge.py $v | tail -n 1)"
done
for v in flerp_nofma noboth npot_level minmax_swap nearest_trunc; do
  echo "$v params s8: $(NTRI=3 /usr/bin/python3 run_mip.py 8 $v params | tail -n 1)"
done
/usr/bin/python3 run_genmip.py 2 > logs/genmip_s2.log 2>&1
/usr/bin/python3 run_genmip.py 3 glgen > logs/genmip_glgen_s3.log 2>&1
/usr/bin/python3 run_glu.py 1 > logs/glu.log 2>&1
echo done
