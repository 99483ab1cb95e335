// Every table.sortable of a report page sorts by a clicked column header: numbers by value (the
// cell's data-v), other cells by text, ascending first and reversed by a second click. A cell
// without a number (an em dash for null, an empty cell) sorts after the numbers either way.
(function () {
  'use strict';
  const key = (cell) => {
    const v = cell ? cell.dataset.v : undefined;
    return v !== undefined && v !== '' ? Number(v) : (cell ? cell.textContent : '');
  };
  for (const table of document.querySelectorAll('table.sortable')) {
    table.querySelectorAll('thead th').forEach((th, column) => {
      th.addEventListener('click', () => {
        const ascending = th.dataset.sort !== 'up';
        for (const other of table.querySelectorAll('thead th')) delete other.dataset.sort;
        th.dataset.sort = ascending ? 'up' : 'down';
        const rows = Array.from(table.tBodies[0].rows);
        rows.sort((a, b) => {
          const x = key(a.children[column]), y = key(b.children[column]);
          const xn = typeof x === 'number', yn = typeof y === 'number';
          if (xn !== yn) return xn ? -1 : 1;
          const order = xn ? x - y : String(x).localeCompare(String(y));
          return ascending ? order : -order;
        });
        for (const tr of rows) table.tBodies[0].appendChild(tr);
      });
    });
  }
})();
