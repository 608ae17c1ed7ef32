id: x
case: sod
