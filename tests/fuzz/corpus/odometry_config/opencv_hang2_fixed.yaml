 -th_p-
g #ph: dense
-
-	À--¤%e--
-
-3e: