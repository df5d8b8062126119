title: a
title: b
