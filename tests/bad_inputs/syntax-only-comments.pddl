; a problem file that lost its contents

  ; nothing here
