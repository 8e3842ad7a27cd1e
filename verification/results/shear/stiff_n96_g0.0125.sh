C=/tmp/runs/capsflow_bench; S=/work/main/apps/scenes/sphere_nh_G0.1.toml
B="--set shell.G=0.0125 --set flow.n=96 --set capsule.refine=4 --set time.t_end=3.2 --set time.vtk_every=0 --set time.output_every=0.32 --set time.adaptive=false -q --no-plot"
$C shear $S $B --set time.integrator='"rk2"' --set time.dt=0.005 --out ref > ref.log 2>&1
$C shear $S $B --set time.integrator='"rk2"' --set time.dt=0.02 --out rk2_002 > rk2_002.log 2>&1
$C shear $S $B --set time.integrator='"rk2"' --set time.adaptive=true --set time.tolerance=1e-3 --set time.dt=0.02 --out rk2_ad > rk2_ad.log 2>&1
$C shear $S $B --set time.integrator='"jfnk"' --set time.dt=0.32 --out jfnk_032 > jfnk_032.log 2>&1
$C shear $S $B --set time.integrator='"jfnk"' --set time.dt=0.16 --out jfnk_016 > jfnk_016.log 2>&1
$C shear $S $B --set time.integrator='"preconditioned"' --set time.dt=0.32 --out pre_032 > pre_032.log 2>&1
$C shear $S $B --set time.integrator='"jfnk"' --set time.adaptive=true --set time.tolerance=1e-3 --set time.dt=0.02 --set time.dt_max=0.32 --out jfnk_ad > jfnk_ad.log 2>&1
