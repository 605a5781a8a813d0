# The arguments of the external planner contract, shared by the hostile planners of this folder:
# sets SCENE, SEED, TIMEOUT and PLAN_OUT from --scene, --seed, --timeout and --plan-out.
while [ $# -gt 0 ]; do
  case "$1" in
    --scene) SCENE=$2 ;;
    --seed) SEED=$2 ;;
    --timeout) TIMEOUT=$2 ;;
    --plan-out) PLAN_OUT=$2 ;;
    *) echo "unknown argument $1" >&2; exit 3 ;;
  esac
  shift 2
done
