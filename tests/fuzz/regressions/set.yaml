#set mesh.blocks.stack[9999999999].nx=3
#set =
#set a..b=1
#set materials.*.x=1
title: x
