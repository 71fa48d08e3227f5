#!/bin/sh
# each variant of mipmodel.py must mismatch; seed 2 basic and seed 5 params, NTRI=2
cd "$(dirname "$0")"
for v in rho_approx exact_log2 special_round no_special ge0 linear_round nearest_floor nearest_trunc perpixel w_round w_255 flerp flerp_nofma noboth npot_level; do
  echo "$v basic: $(NTRI=2 /usr/bin/python3 run_mip.py 2 $v | tail -n 1)"
done
for v in minmax_swap noquant nounitbias rho_level0 nearest_floor no_special special_round; do
  echo "$v params: $(NTRI=2 /usr/bin/python3 run_mip.py 5 $v params | tail -n 1)"
done
